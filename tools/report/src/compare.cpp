// compare (report.hpp, docs/report.md).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "dsc/report/charts.hpp"
#include "dsc/report/report.hpp"
#include "page.hpp"

namespace dsc::report {

namespace {

constexpr EvalTest kTests[] = {EvalTest::kEstimation, EvalTest::kIsolation,
                               EvalTest::kClassification};

// A Markdown table (as markdown_table() writes it) as an HTML table.
std::string html_table(const std::string& md) {
  std::string out = "<table>\n";
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < md.size()) {
    const std::size_t end = md.find('\n', pos);
    const std::string line =
        md.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? md.size() : end + 1;
    if (line.size() < 2 || line[0] != '|') continue;
    if (line_no++ == 1) continue;  // the |---| row
    const char* cell = line_no == 1 ? "th" : "td";
    out += "<tr>";
    std::size_t a = 1;
    while (a < line.size()) {
      const std::size_t b = line.find('|', a);
      if (b == std::string::npos) break;
      std::string v = line.substr(a, b - a);
      while (!v.empty() && v.front() == ' ') v.erase(v.begin());
      while (!v.empty() && v.back() == ' ') v.pop_back();
      out += fmt::format("<{0}>{1}</{0}>", cell, html_escape(v));
      a = b + 1;
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

struct Key {
  std::string run;
  int index;
  bool operator<(const Key& o) const { return run != o.run ? run < o.run : index < o.index; }
};

// The score aggregation every folder has (the first folder's order).
std::optional<ScoreAggregation> shared_score(const std::vector<Folder>& folders) {
  for (const ScoreAggregation s : folders.front().table.scores) {
    if (std::all_of(folders.begin(), folders.end(), [&](const Folder& f) {
          return std::find(f.table.scores.begin(), f.table.scores.end(), s) != f.table.scores.end();
        })) {
      return s;
    }
  }
  return std::nullopt;
}

std::size_t score_index(const SampleTable& t, ScoreAggregation s) {
  return static_cast<std::size_t>(std::find(t.scores.begin(), t.scores.end(), s) -
                                  t.scores.begin());
}

// Each folder restricted to the samples (run, index, with an Error) that all
// folders have; `note` says what was dropped.
std::vector<Folder> on_shared_samples(const std::vector<Folder>& folders, std::string& note) {
  std::set<Key> shared;
  bool first = true;
  for (const Folder& f : folders) {
    std::set<Key> keys;
    for (const TableSample& s : f.table.samples) {
      if (s.error) keys.insert(Key{f.table.runs[s.run].name, s.index});
    }
    if (first) {
      shared = keys;
      first = false;
    } else {
      std::set<Key> both;
      std::set_intersection(shared.begin(), shared.end(), keys.begin(), keys.end(),
                            std::inserter(both, both.begin()));
      shared = std::move(both);
    }
  }
  std::vector<Folder> out;
  bool same = true;
  std::size_t error_differs = 0;
  for (const Folder& f : folders) {
    std::vector<std::size_t> keep;
    for (std::size_t s = 0; s < f.table.samples.size(); ++s) {
      const TableSample& smp = f.table.samples[s];
      if (smp.error && shared.count(Key{f.table.runs[smp.run].name, smp.index})) keep.push_back(s);
    }
    if (keep.size() != f.table.samples.size()) same = false;
    Folder g{f.label, f.dir, select_samples(f.table, keep), {}};
    g.analysis = analyze(g.table, f.analysis.options);
    out.push_back(std::move(g));
  }
  std::map<Key, std::optional<double>> first_error;
  for (const TableSample& smp : out.front().table.samples) {
    first_error[Key{out.front().table.runs[smp.run].name, smp.index}] = smp.error;
  }
  std::set<Key> differs;
  for (std::size_t j = 1; j < out.size(); ++j) {
    for (const TableSample& smp : out[j].table.samples) {
      const Key key{out[j].table.runs[smp.run].name, smp.index};
      if (first_error[key] != smp.error) differs.insert(key);
    }
  }
  error_differs = differs.size();
  if (!same) {
    note += fmt::format(
        "The folders' samples differ: compared on the {} samples (run, sample "
        "index, with an Error) they share",
        shared.size());
    for (const Folder& f : folders) {
      note += fmt::format("; {} has {}", f.label, f.table.samples.size());
    }
    note += ". ";
  }
  if (error_differs > 0) {
    note += fmt::format(
        "Error differs on {} of the shared samples (another sensor model, truth "
        "map or build): each folder's statistics use its own Errors. ",
        error_differs);
  }
  return out;
}

struct Row {
  std::string indicator;
  std::vector<std::optional<double>> values;  // per folder (nullopt: absent or undefined)
  std::vector<bool> present;
  std::optional<std::size_t> winner;  // the best folder (when not a tie)
  bool tie = false;                   // the best value is shared (as printed)
};

std::vector<Row> rows_for(const std::vector<Folder>& fs_, ScoreAggregation score, EvalTest test) {
  std::set<std::string> names;
  for (const Folder& f : fs_) {
    for (const TableIndicator& i : f.table.indicators) names.insert(i.name);
  }
  std::vector<Row> rows;
  for (const std::string& name : names) {
    Row r;
    r.indicator = name;
    bool bounded = false;
    for (const Folder& f : fs_) {
      const auto it = std::find_if(f.table.indicators.begin(), f.table.indicators.end(),
                                   [&](const TableIndicator& i) { return i.name == name; });
      if (it == f.table.indicators.end()) {
        r.values.emplace_back(std::nullopt);
        r.present.push_back(false);
        continue;
      }
      bounded = bounded || it->bounded;
      const auto idx = static_cast<std::size_t>(it - f.table.indicators.begin());
      const TestSummary* s = find_summary(f.analysis, score_index(f.table, score), idx, test);
      r.values.push_back(s ? s->best : std::nullopt);
      r.present.push_back(true);
    }
    // The winner is strictly better than every other folder; equal values
    // (e.g. the same indicator on the same data) are a tie: no winner.
    for (std::size_t j = 0; j < r.values.size(); ++j) {
      if (!r.values[j]) continue;
      if (!r.winner ||
          best_key(*r.values[j], test, bounded) > best_key(*r.values[*r.winner], test, bounded)) {
        r.winner = j;
      }
    }
    if (r.winner) {
      for (std::size_t j = 0; j < r.values.size(); ++j) {
        if (j != *r.winner && r.values[j] &&
            format_statistic(r.values[j], test) == format_statistic(r.values[*r.winner], test)) {
          r.tie = true;
        }
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

const char* test_title(EvalTest t) {
  switch (t) {
    case EvalTest::kEstimation:
      return "Estimation — best Pearson r (largest; |r| for bounded scores)";
    case EvalTest::kIsolation:
      return "Isolation — best Δ² (smallest)";
    case EvalTest::kClassification:
      break;
  }
  return "Classification — best FLD (largest)";
}

std::string verdict(const std::vector<Folder>& fs_, const std::vector<Row>& rows, EvalTest test) {
  std::vector<int> wins(fs_.size(), 0);
  std::optional<std::size_t> top_row;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const bool everywhere =
        std::all_of(r.present.begin(), r.present.end(), [](bool b) { return b; });
    if (r.winner && !r.tie && everywhere) ++wins[*r.winner];
    if (r.winner &&
        (!top_row || best_key(*r.values[*r.winner], test, false) >
                         best_key(*rows[*top_row].values[*rows[*top_row].winner], test, false))) {
      top_row = i;
    }
  }
  std::string s = "Verdict:";
  for (std::size_t j = 0; j < fs_.size(); ++j) {
    s += fmt::format(" {} wins {} indicator{} present in every folder{}", fs_[j].label, wins[j],
                     wins[j] == 1 ? "" : "s", j + 1 < fs_.size() ? ";" : ".");
  }
  if (top_row) {
    const Row& r = rows[*top_row];
    s += fmt::format(" Best overall: {} in {} ({}).", r.indicator, fs_[*r.winner].label,
                     format_statistic(r.values[*r.winner], test));
  }
  return s;
}

std::string markdown_table(const std::vector<Folder>& fs_, const std::vector<Row>& rows,
                           EvalTest test) {
  std::string s = "| indicator |";
  for (const Folder& f : fs_) s += " " + f.label + " |";
  for (std::size_t j = 1; j < fs_.size(); ++j)
    s += " " + fs_[j].label + " − " + fs_[0].label + " |";
  s += " wins |\n|---|";
  for (std::size_t j = 0; j < 2 * fs_.size(); ++j) s += "---|";
  s += "\n";
  for (const Row& r : rows) {
    s += "| " + r.indicator + " |";
    for (std::size_t j = 0; j < fs_.size(); ++j) {
      s += fmt::format(" {} |", r.present[j] ? format_statistic(r.values[j], test) : "absent");
    }
    for (std::size_t j = 1; j < fs_.size(); ++j) {
      const bool both = r.values[j] && r.values[0];
      // Values that print alike differ by "0", never by "-0.000".
      const bool same_text =
          both && format_statistic(r.values[j], test) == format_statistic(r.values[0], test);
      s += fmt::format(" {} |", !both       ? std::string("—")
                                : same_text ? std::string("0")
                                            : format_statistic(*r.values[j] - *r.values[0], test));
    }
    const bool everywhere =
        std::all_of(r.present.begin(), r.present.end(), [](bool b) { return b; });
    std::string only;
    if (!everywhere) {
      for (std::size_t j = 0; j < fs_.size(); ++j) {
        if (!r.present[j]) continue;
        only += only.empty() ? "only in " : ", ";
        only += fs_[j].label;
      }
    }
    s += fmt::format(" {} |\n", !everywhere ? only
                                : r.tie     ? std::string("tie")
                                : r.winner  ? fs_[*r.winner].label
                                            : std::string("—"));
  }
  return s;
}

// Environment × sensor groups every folder has.
std::vector<std::pair<std::string, std::string>> shared_groups(const std::vector<Folder>& fs_) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const GroupSummary& g : fs_.front().analysis.groups) {
    const bool all = std::all_of(fs_.begin(), fs_.end(), [&](const Folder& f) {
      return std::any_of(
          f.analysis.groups.begin(), f.analysis.groups.end(), [&](const GroupSummary& h) {
            return h.environment == g.environment && h.sensors == g.sensors && h.with_error > 0;
          });
    });
    if (all && g.with_error > 0) out.emplace_back(g.environment, g.sensors);
  }
  return out;
}

std::vector<Folder> group_subset(const std::vector<Folder>& fs_, const std::string& env,
                                 const std::string& sensors) {
  std::vector<Folder> out;
  for (const Folder& f : fs_) {
    std::vector<std::size_t> keep;
    for (std::size_t s = 0; s < f.table.samples.size(); ++s) {
      const TableRun& r = f.table.runs[f.table.samples[s].run];
      if (r.entry == env && r.sensors == sensors) keep.push_back(s);
    }
    Folder g{f.label, f.dir, select_samples(f.table, keep), {}};
    g.analysis = analyze(g.table, f.analysis.options);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

Comparison compare(const std::vector<Folder>& folders) {
  Comparison c;
  std::string note;
  const std::vector<Folder> fs_ = on_shared_samples(folders, note);
  const auto score = shared_score(fs_);
  std::string title = "Comparison: ";
  for (std::size_t j = 0; j < fs_.size(); ++j) {
    if (j > 0) title += " vs ";
    title += fs_[j].label;
  }
  std::string md = "# " + title + "\n\n";
  if (!score) {
    md += "The folders have no conflict-score aggregation in common: nothing to compare.\n";
    c.markdown = md;
    c.html = page("dsconflict compare", "<pre>" + html_escape(md) + "</pre>");
    return c;
  }
  md += note;
  md += fmt::format(
      "Conflict score `{}`; each folder's own classification rule; Best over each "
      "indicator's points (docs/evaluation.md).\n\n",
      to_string(*score));
  std::string html = "<h1>" + html_escape(title) + "</h1>\n<p>" + html_escape(note) + "</p>\n";
  for (const EvalTest test : kTests) {
    const std::vector<Row> rows = rows_for(fs_, *score, test);
    md += fmt::format("## {}\n\n{}\n{}\n\n", test_title(test), markdown_table(fs_, rows, test),
                      verdict(fs_, rows, test));
    GroupedBars g;
    g.title = test_title(test);
    g.y_label = test == EvalTest::kEstimation ? "r" : test == EvalTest::kIsolation ? "Δ²" : "FLD";
    for (const Folder& f : fs_) g.series.push_back(f.label);
    g.values.resize(fs_.size());
    for (const Row& r : rows) {
      g.categories.push_back(r.indicator);
      for (std::size_t j = 0; j < fs_.size(); ++j) g.values[j].push_back(r.values[j]);
    }
    html += "<h2>" + html_escape(test_title(test)) + "</h2>\n<figure class=test>" +
            grouped_bars(g) + "</figure>\n" + html_table(markdown_table(fs_, rows, test)) +
            "<p><b>" + html_escape(verdict(fs_, rows, test)) + "</b></p>\n";
  }
  const auto groups = shared_groups(fs_);
  if (!groups.empty()) {
    md += "## Per environment × sensor\n\n";
    html += "<h2>Per environment × sensor</h2>\n";
    for (const auto& [env, sensors] : groups) {
      const std::vector<Folder> sub = group_subset(fs_, env, sensors);
      md += fmt::format("### {} × {}\n\n", env, sensors);
      html += fmt::format("<h3>{} × {}</h3>\n", html_escape(env), html_escape(sensors));
      for (const EvalTest test : kTests) {
        const std::vector<Row> rows = rows_for(sub, *score, test);
        md += fmt::format("{}\n\n{}\n{}\n\n", test_title(test), markdown_table(sub, rows, test),
                          verdict(sub, rows, test));
        html += "<p><b>" + html_escape(test_title(test)) + "</b></p>" +
                html_table(markdown_table(sub, rows, test)) + "<p>" +
                html_escape(verdict(sub, rows, test)) + "</p>\n";
      }
    }
  }
  c.markdown = md;
  c.html = page("dsconflict compare", html);
  return c;
}

}  // namespace dsc::report
