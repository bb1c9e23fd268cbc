// Running every job of an experiment in parallel (docs/design.md §6).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <exception>

#include "dsc/experiment.hpp"
#include "dsc/resolved_plugins.hpp"
#include "fork_join_annotation.hpp"

namespace dsc {

std::vector<RunResult> run_all(const Config& config, const ResolvedPlugins& plugins,
                               const RunInputs& inputs, const std::vector<RunJob>& jobs,
                               const RunOptions& options) {
  std::vector<RunResult> results(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  const int threads = options.jobs > 0 ? options.jobs : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  // One task per job; each job writes only its own slot, so the results do
  // not depend on the number of threads or the order jobs finish in. The
  // body is named before fork(), so that building it is part of what happens
  // before the workers run (for ThreadSanitizer).
  using Annotation = detail::ForkJoinAnnotation;
  const auto body = [&](std::size_t i) {
    const Annotation::Body annotated;
    try {
      results[i] = run_job(config, plugins, inputs, jobs[i], options);
    } catch (...) {
      errors[i] = std::current_exception();
    }
    if (options.progress) {
      RunProgress p;
      p.job = &jobs[i];
      p.distance_m = results[i].distance_m;
      p.scans = results[i].scans;
      p.samples = static_cast<int>(results[i].samples.size());
      p.finished = true;
      p.failed = static_cast<bool>(errors[i]);
      p.seconds = results[i].seconds;
      options.progress(p);
    }
  };
  arena.execute([&] {
    Annotation::fork();
    // One task per job (step 1, simple_partitioner: no two jobs in one task).
    tbb::parallel_for(std::size_t{0}, jobs.size(), std::size_t{1}, body, tbb::simple_partitioner());
    Annotation::join();
  });
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);  // the first failing job, in job order
  }
  return results;
}

}  // namespace dsc
