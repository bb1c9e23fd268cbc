// learned.csv, learned.md and the held-out section of summary.md (learn.hpp,
// docs/learning.md).
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dsc/error.hpp"
#include "dsc/learn.hpp"

namespace fs = std::filesystem;

namespace dsc {

namespace {

// A rate in whole percent, "—" when undefined.
std::string percent(const std::optional<double>& v) {
  return v ? fmt::format("{:.0f} %", 100.0 * *v) : "—";
}

std::string shown(const std::optional<double>& v, EvalTest test) {
  return format_statistic(v, test);
}

const LearnedChoice& choice_of(const SampleTable& t, const Learning& l, std::size_t fold,
                               std::size_t score_slot, std::size_t indicator,
                               std::size_t test_slot) {
  const std::size_t n_tests = l.options.tests.size();
  return l
      .choices[((fold * l.scores.size() + score_slot) * t.indicators.size() + indicator) * n_tests +
               test_slot];
}

const LearnedSummary* summary_of(const Learning& l, std::size_t k, std::size_t indicator,
                                 EvalTest test) {
  for (const LearnedSummary& s : l.summary) {
    if (s.score == k && s.indicator == indicator && s.test == test) return &s;
  }
  return nullptr;
}

std::string point_label(const SampleTable& t, std::size_t indicator,
                        const std::optional<std::size_t>& point) {
  return point ? t.indicators[indicator].point_label(*point) : "—";
}

// The summaries of aggregation k and one test, best held-out mean first,
// then those without a held-out value in table order.
std::vector<const LearnedSummary*> ranked(const Learning& l, std::size_t k, EvalTest test) {
  std::vector<const LearnedSummary*> out;
  for (const LearnedSummary& s : l.summary) {
    if (s.score == k && s.test == test) out.push_back(&s);
  }
  std::stable_sort(out.begin(), out.end(), [](const LearnedSummary* a, const LearnedSummary* b) {
    const std::size_t ra = a->rank == 0 ? static_cast<std::size_t>(-1) : a->rank;
    const std::size_t rb = b->rank == 0 ? static_cast<std::size_t>(-1) : b->rank;
    return ra < rb;
  });
  return out;
}

std::string spread(const LearnedSummary& s) {
  if (!s.test_min) return "—";
  return shown(s.test_min, s.test) + " – " + shown(s.test_max, s.test);
}

std::string same_point(const LearnedSummary& s) {
  return fmt::format("{}/{}", s.modal_count, s.folds);
}

// "narrow: threshold=2 (> 0); wide: …" — each fold's held-out value and the
// point chosen without it.
std::string chosen(const SampleTable& t, const Learning& l, std::size_t score_slot,
                   std::size_t indicator, std::size_t test_slot) {
  std::string s;
  for (std::size_t f = 0; f < l.folds.size(); ++f) {
    const LearnedChoice& c = choice_of(t, l, f, score_slot, indicator, test_slot);
    s += fmt::format("{}{}: {}", f == 0 ? "" : "; ", l.folds[f].held_out,
                     point_label(t, indicator, c.point));
    if (c.test == EvalTest::kClassification && c.threshold) {
      s += fmt::format(" (> {:.4g})", *c.threshold);
    }
  }
  return s;
}

std::string fold_table(const Learning& l) {
  std::string s =
      "| fold | held out | training samples | training degraded | held-out samples | held-out "
      "degraded |\n|---|---|---|---|---|---|\n";
  for (std::size_t f = 0; f < l.folds.size(); ++f) {
    const Fold& fold = l.folds[f];
    s += fmt::format("| {} | {} | {} | {} | {} | {} |\n", f + 1, fold.held_out, fold.train.size(),
                     fold.train_degraded, fold.test.size(), fold.test_degraded);
  }
  return s;
}

const char* criterion(EvalTest test) {
  switch (test) {
    case EvalTest::kEstimation:
      return "the point of largest training r (largest |r| for a bounded indicator; its held-out r "
             "is then taken in the training direction, sign(r_train)·r_test)";
    case EvalTest::kIsolation:
      return "the point of smallest training mean Δ²";
    case EvalTest::kClassification:
      return "the point of largest training FLD, and at it the score threshold t of smallest "
             "training balanced error (fp + fn)/2 (score > t means degraded; ties: the smallest "
             "t); fp and fn are the held-out rates of that rule";
  }
  return "";
}

const char* statistic_name(EvalTest test) {
  switch (test) {
    case EvalTest::kEstimation:
      return "r";
    case EvalTest::kIsolation:
      return "Δ²";
    case EvalTest::kClassification:
      return "FLD";
  }
  return "";
}

// One test of one aggregation: the held-out table, ranked.
std::string test_section(const SampleTable& t, const Learning& l, std::size_t score_slot,
                         std::size_t test_slot, bool rates, int heading) {
  const std::size_t k = l.scores[score_slot];
  const EvalTest test = l.options.tests[test_slot];
  const char* name = statistic_name(test);
  std::string s = fmt::format("{} {} — held-out {} at {}\n\n", std::string(heading, '#'),
                              to_string(test), name, criterion(test));
  s += fmt::format(
      "| rank | indicator | held-out {} (mean over folds) | σ | min – max | folds | "
      "pooled held-out {} |",
      name, name);
  if (rates) s += " fp | fn | balanced error |";
  s += fmt::format(
      " in-sample Best | Best point | optimism | same point | chosen without each {} |\n",
      to_string(l.options.by));
  s += rates ? "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
             : "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const LearnedSummary* ls : ranked(l, k, test)) {
    s += fmt::format(
        "| {} | {} | {} | {} | {} | {}/{} | {} |", ls->rank == 0 ? "—" : std::to_string(ls->rank),
        t.indicators[ls->indicator].name, shown(ls->test_mean, test), shown(ls->test_sd, test),
        spread(*ls), ls->defined, ls->folds, shown(ls->pooled, test));
    if (rates) {
      s += fmt::format(" {} | {} | {} |", percent(ls->fp_rate), percent(ls->fn_rate),
                       percent(ls->balanced_error));
    }
    s += fmt::format(" {} | {} | {} | {} | {} |\n", shown(ls->in_sample_best, test),
                     point_label(t, ls->indicator, ls->in_sample_point), shown(ls->optimism, test),
                     same_point(*ls), chosen(t, l, score_slot, ls->indicator, test_slot));
  }
  return s + "\n";
}

std::string by_phrase(FoldBy by) { return "leave one " + std::string(to_string(by)) + " out"; }

std::string stability_table(const SampleTable& t, const Learning& l, std::size_t score_slot) {
  const std::size_t k = l.scores[score_slot];
  std::string s = "| indicator |";
  std::string rule = "|---|";
  for (const EvalTest test : l.options.tests) {
    s += fmt::format(" {}: same point | distinct points | held-out σ |", to_string(test));
    rule += "---|---|---|";
  }
  s += "\n" + rule + "\n";
  std::vector<std::size_t> order(t.indicators.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return t.indicators[a].name < t.indicators[b].name;
  });
  for (const std::size_t i : order) {
    s += "| " + t.indicators[i].name + " |";
    for (const EvalTest test : l.options.tests) {
      const LearnedSummary* ls = summary_of(l, k, i, test);
      if (ls == nullptr) {
        s += " — | — | — |";
        continue;
      }
      s += fmt::format(" {} | {} | {} |", same_point(*ls), ls->distinct_points,
                       shown(ls->test_sd, test));
    }
    s += "\n";
  }
  return s + "\n";
}

// Writes `text` to dir/name through a temporary name and a rename.
void write_atomically(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path file = dir / name;
  const fs::path tmp = dir / ("." + name + ".partial");
  try {
    {
      auto out = fmt::output_file(tmp.string());
      out.print("{}", text);
    }
    fs::rename(tmp, file);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw DataError(Location{file.string()}, std::string("cannot write: ") + e.what());
  }
}

std::string learned_csv(const SampleTable& t, const Learning& l) {
  std::string s =
      "fold,held_out,indicator,score,test,point,threshold,train_value,test_value,test_r,test_fld,"
      "test_delta2,test_fp_rate,test_fn_rate,train_n,train_degraded,test_n,test_degraded\n";
  for (const LearnedChoice& c : l.choices) {
    const Fold& f = l.folds[c.fold];
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.fold + 1,
                     csv_field(f.held_out), csv_field(t.indicators[c.indicator].name),
                     to_string(t.scores[c.score]), to_string(c.test),
                     c.point ? csv_field(t.indicators[c.indicator].point_label(*c.point)) : "",
                     csv_value(c.threshold), csv_value(c.train_value), csv_value(c.test_value),
                     csv_value(c.test_r), csv_value(c.test_fld), csv_value(c.test_delta2),
                     csv_value(c.test_fp_rate), csv_value(c.test_fn_rate), f.train.size(),
                     f.train_degraded, f.test.size(), f.test_degraded);
  }
  return s;
}

// The point of `indicator` whose only swept parameter has the value v.
std::optional<std::size_t> point_with(const TableIndicator& ind, double v) {
  if (ind.sweep.size() != 1) return std::nullopt;
  for (std::size_t p = 0; p < ind.sweep[0].size(); ++p) {
    if (std::abs(ind.sweep[0][p] - v) < 1e-9) return p;
  }
  return std::nullopt;
}

// The text on Gambino at threshold 2.0 under honest choice (classification
// at test slot `test_slot`, aggregation slot `score_slot`); empty without a
// gambino.
std::string gambino_text(const SampleTable& t, const Learning& l, std::size_t score_slot,
                         std::size_t test_slot) {
  const std::size_t k = l.scores[score_slot];
  std::size_t gi = t.indicators.size();
  for (std::size_t i = 0; i < t.indicators.size(); ++i) {
    if (t.indicators[i].plugin == "gambino") {
      gi = i;
      break;
    }
  }
  if (gi == t.indicators.size()) return "";
  const TableIndicator& g = t.indicators[gi];
  const LearnedSummary* gs = summary_of(l, k, gi, EvalTest::kClassification);
  if (gs == nullptr) return "";
  const std::optional<std::size_t> two = point_with(g, 2.0);
  std::size_t at_two = 0;
  std::string picks;
  for (std::size_t f = 0; f < l.folds.size(); ++f) {
    const LearnedChoice& c = choice_of(t, l, f, score_slot, gi, test_slot);
    if (two && c.point == two) ++at_two;
    picks += fmt::format("{}{} without {}", f == 0 ? "" : ", ", point_label(t, gi, c.point),
                         l.folds[f].held_out);
  }
  const LearnedSummary* best = nullptr;  // rank 1: the smallest pooled balanced error
  std::size_t ranked_n = 0;
  for (const LearnedSummary& x : l.summary) {
    if (x.score != k || x.test != EvalTest::kClassification || x.rank == 0) continue;
    ++ranked_n;
    if (x.rank == 1) best = &x;
  }
  std::string s;
  if (two) {
    const PointStats* in = nullptr;
    for (const PointStats& p : l.in_sample.points) {
      if (p.score == k && p.point == t.offset(gi) + *two) in = &p;
    }
    if (in != nullptr) {
      s += fmt::format(
          "In-sample, threshold 2.0 has FLD {} and, with the paper's rule score > 0, "
          "false positives {} and false negatives {} (paper 0 % and 7 %). ",
          shown(in->fld, EvalTest::kClassification), percent(in->fp_rate), percent(in->fn_rate));
    }
  }
  s += fmt::format(
      "Chosen on the training samples alone, the point was {}{}; held out, with the "
      "score thresholds learned beside it, it had false positives {} and false "
      "negatives {} (balanced error {}; pooled FLD {}): rank {} of {}. ",
      picks,
      two ? fmt::format(" — threshold 2.0 in {} of {} folds", at_two, l.folds.size())
          : std::string(),
      percent(gs->fp_rate), percent(gs->fn_rate), percent(gs->balanced_error),
      shown(gs->pooled, EvalTest::kClassification), gs->rank == 0 ? "—" : std::to_string(gs->rank),
      ranked_n);
  const bool all_two = two && at_two == l.folds.size();
  if (gs->rank == 1 && all_two) {
    s += "So Gambino at 2.0 is still the best when chosen honestly.";
  } else if (gs->rank == 1) {
    s += "So Gambino is still the best indicator when chosen honestly, but not at 2.0.";
  } else {
    s += fmt::format("So Gambino at 2.0 is not the best when chosen honestly: {}",
                     best == nullptr
                         ? std::string("no indicator has held-out rates.")
                         : fmt::format("{} does better held out (false positives {}, false "
                                       "negatives {}, balanced error {}).",
                                       t.indicators[best->indicator].name, percent(best->fp_rate),
                                       percent(best->fn_rate), percent(best->balanced_error)));
  }
  return s;
}

std::string gambino_paragraph(const SampleTable& t, const Learning& l, std::size_t score_slot,
                              std::size_t test_slot) {
  const std::string text = gambino_text(t, l, score_slot, test_slot);
  if (text.empty()) return "";
  return fmt::format("**Gambino at 2.0, chosen honestly ({}).** {}", by_phrase(l.options.by), text);
}

}  // namespace

std::string gambino_held_out_text(const SampleTable& table, const Learning& learning,
                                  std::size_t score_slot) {
  const auto& tests = learning.options.tests;
  const auto it = std::find(tests.begin(), tests.end(), EvalTest::kClassification);
  if (it == tests.end() || score_slot >= learning.scores.size()) return "";
  return gambino_text(table, learning, score_slot, static_cast<std::size_t>(it - tests.begin()));
}

std::optional<Learning> held_out_classification(const SampleTable& t, const Analysis& a) {
  std::vector<std::string> envs;
  for (const TableSample& smp : t.samples) {
    const std::string& e = t.runs[smp.run].entry;
    if (smp.error && std::find(envs.begin(), envs.end(), e) == envs.end()) envs.push_back(e);
  }
  if (envs.size() < 2) return std::nullopt;
  LearnOptions o;
  o.by = FoldBy::kEnvironment;
  o.tests = {EvalTest::kClassification};
  o.error_threshold = a.options.error_threshold;
  o.score = a.options.score;
  return learn(t, o);
}

std::string format_learning(const SampleTable& t, const Learning& l) {
  std::string s =
      fmt::format("# {}: thresholds chosen on some samples, tested on others\n\n", t.name);
  s += fmt::format(
      "Folds: {} ({} folds). In each fold, every indicator's parameter point is chosen on the "
      "training samples by the test's criterion and applied unchanged to the held-out samples; "
      "the tables give what it achieves there (mean over the folds where defined), ranked, beside "
      "the in-sample Best over every sample (summary.csv). *Pooled*: the statistic over every "
      "held-out sample together, each scored at the point chosen without it — the figure "
      "comparable with the in-sample Best, which pools every sample too (a single fold's FLD "
      "lacks the spread between environments and runs high). *Optimism* = in-sample Best − "
      "pooled (for Δ²: pooled − Best): how much the in-sample figure flatters. Ranked by the "
      "pooled figure; classification by the pooled balanced error of the learned thresholds "
      "(ties: pooled FLD). *Same point*: the folds that chose the most frequent point. {}\n\n",
      by_phrase(l.options.by), l.folds.size(), rule_description(t, l.in_sample));
  s += fold_table(l);
  for (std::size_t kk = 0; kk < l.scores.size(); ++kk) {
    s += fmt::format("\n## Conflict score `{}`\n\n", to_string(t.scores[l.scores[kk]]));
    for (std::size_t j = 0; j < l.options.tests.size(); ++j) {
      s += test_section(t, l, kk, j, l.options.tests[j] == EvalTest::kClassification, 3);
      if (l.options.tests[j] == EvalTest::kClassification) {
        const std::string g = gambino_paragraph(t, l, kk, j);
        if (!g.empty()) s += g + "\n\n";
      }
    }
    s += "### Stability over the folds\n\n";
    s += stability_table(t, l, kk);
  }
  return s;
}

void write_learning(const fs::path& dir, const SampleTable& t, const Learning& l) {
  write_atomically(dir, "learned.csv", learned_csv(t, l));
  write_atomically(dir, "learned.md", format_learning(t, l));
}

std::string format_held_out_section(const SampleTable& t, const Analysis& a) {
  const std::optional<Learning> held = held_out_classification(t, a);
  if (!held) return "";
  const Learning& l = *held;
  std::vector<std::string> envs;
  for (const Fold& f : l.folds) envs.push_back(f.held_out);
  std::string s = fmt::format(
      "## Held-out classification (leave one environment out)\n\n"
      "The in-sample Best above picks each indicator's point on the same samples it reports on. "
      "Here the point (largest FLD) and a score threshold (smallest balanced error (fp + fn)/2, "
      "score > t means degraded) are chosen on every environment but one and applied unchanged "
      "to the one left out ({}; {} folds). Ranked by the balanced error of the learned thresholds "
      "over every held-out sample; *pooled* FLD is over every held-out sample at the point "
      "chosen without it, comparable with the in-sample Best. `dsconflict learn` "
      "(docs/learning.md) gives the other tests and fold columns.\n\n",
      fmt::join(envs, ", "), l.folds.size());
  for (std::size_t kk = 0; kk < l.scores.size(); ++kk) {
    s += fmt::format("### Held out, conflict score `{}`\n\n", to_string(t.scores[l.scores[kk]]));
    std::string table = test_section(t, l, kk, 0, true, 4);
    table = table.substr(table.find('\n') + 2);  // drop the heading: the section says it
    s += table;
    const std::string g = gambino_paragraph(t, l, kk, 0);
    if (!g.empty()) s += g + "\n\n";
  }
  return s;
}

}  // namespace dsc
