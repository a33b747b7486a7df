// crush-post batch: what the cases resolve against one axis (rpm, V, C). Per series (the cases that
// differ only in the axis) and measure: the monotone trend, a peak or dip inside the range, the
// differences of neighbouring cases, and the seeds per case that would resolve them
// (src/model/statistics.h); tables, JSON and sentences for a README.
#include "post/post.h"

#include "model/arguments.h"
#include "model/statistics.h"

#include <algorithm>
#include <cmath>

namespace crush::post {
namespace {

constexpr double kAlpha = 0.05, kPower = 0.8;

struct Series {
  std::string name;
  std::vector<const BatchGroup *> cases;
};

std::vector<Series> axis_series(const std::vector<BatchGroup> &groups, const std::string &axis) {
  const std::vector<const BatchGroup *> rows = sorted_in_series(groups, axis);
  const std::vector<std::string> keys = series_keys(rows, axis);
  std::vector<Series> out;
  for (const BatchGroup *g : rows) {
    const std::string name = series_name(*g, keys);
    auto at = std::find_if(out.begin(), out.end(), [&](const Series &s) { return s.name == name; });
    if (at == out.end()) at = out.insert(out.end(), Series{name, {}});
    at->cases.push_back(g);
  }
  return out;
}

struct Step {
  stats::Contrast difference;  // later − earlier case
  std::optional<int> seeds;
};

struct Trend {
  std::string series, measure;
  std::vector<std::string> levels;
  std::vector<stats::Summary> cases;
  std::optional<stats::RankTrend> rank;  // over the runs: needs their values
  std::optional<stats::Contrast> line;   // over the means: needs 2 runs per case
  double line_scale = 1.0;               // Σ c_i²: slope = contrast / scale
  std::optional<int> line_seeds;
  std::optional<stats::Peak> peak, dip;
  std::vector<std::optional<Step>> steps;
  int runs = 0;
  // The trend test that decides: Jonckheere–Terpstra where the runs are there, else the line.
  std::string test() const { return rank ? "Jonckheere-Terpstra" : line ? "Welch straight line" : ""; }
  double p() const { return rank ? rank->p : line ? line->p : 1.0; }
  int direction() const {
    if (p() >= kAlpha) return 0;
    if (rank) return rank->statistic > rank->mean ? 1 : -1;
    return line->estimate > 0.0 ? 1 : -1;
  }
};

std::optional<Trend> measure_trend(const Series &series, const std::string &axis, const std::string &measure) {
  Trend t;
  t.series = series.name;
  t.measure = measure;
  std::vector<double> x;
  std::vector<std::vector<double>> runs;
  bool have_runs = true;
  for (const BatchGroup *g : series.cases) {
    const auto m = g->measures.find(measure);
    if (m == g->measures.end()) return std::nullopt;
    t.levels.push_back(*g->parameter(axis));
    t.cases.push_back({m->second.n, m->second.mean, m->second.sd});
    t.runs += m->second.n;
    const auto v = g->values.find(measure);
    have_runs = have_runs && v != g->values.end() && static_cast<int>(v->second.size()) == m->second.n;
    if (have_runs) runs.push_back(v->second);
    x.push_back(args::parse_real(t.levels.back()).value_or(static_cast<double>(x.size())));
  }
  if (t.cases.size() < 2) return std::nullopt;
  if (have_runs) t.rank = stats::jonckheere_terpstra(runs);
  const bool variances = std::all_of(t.cases.begin(), t.cases.end(), [](const stats::Summary &s) { return s.n >= 2; });
  if (variances) {
    const std::vector<double> c = stats::linear_trend_weights(x);
    t.line = stats::welch_contrast(t.cases, c);
    t.line_scale = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) t.line_scale += c[i] * (x[i] - x.front());
    t.line_seeds = stats::seeds_for_power(t.cases, c, kPower, kAlpha);
    if (t.cases.size() >= 3) {
      t.peak = stats::welch_peak(t.cases);
      t.dip = stats::welch_peak(t.cases, true);
    }
  }
  for (std::size_t i = 0; i + 1 < t.cases.size(); ++i) {
    if (!variances) {
      t.steps.emplace_back();
      continue;
    }
    t.steps.push_back(Step{stats::welch_difference(t.cases[i], t.cases[i + 1]),
                           stats::seeds_for_power({t.cases[i], t.cases[i + 1]}, {-1.0, 1.0}, kPower, kAlpha)});
  }
  return t;
}

std::string num(double v) { return format("%.6g", v); }
std::string seeds_text(const std::optional<int> &n) { return n ? std::to_string(*n) : ""; }
std::string joined(const std::vector<std::string> &parts, const std::string &sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}
std::string direction_word(int d) { return d > 0 ? "increases" : d < 0 ? "decreases" : "not resolved"; }

std::string trends_csv(const std::string &axis, const std::vector<Trend> &trends) {
  std::string text =
      "axis,series,measure,cases,runs,levels,means,direction,test,p,jt_statistic,jt_mean,jt_sd,jt_p_increase,"
      "jt_p_decrease,jt_p,jt_method,slope,slope_ci95,slope_df,slope_p,slope_seeds_80,peak_at,peak_p,dip_at,dip_p\n";
  for (const Trend &t : trends) {
    std::vector<std::string> means;
    for (const stats::Summary &s : t.cases) means.push_back(num(s.mean));
    text += axis + "," + t.series + "," + t.measure + "," + std::to_string(t.cases.size()) + "," +
            std::to_string(t.runs) + "," + joined(t.levels, ";") + "," + joined(means, ";") + "," +
            direction_word(t.direction()) + "," + t.test() + "," + num(t.p()) + ",";
    if (t.rank)
      text += num(t.rank->statistic) + "," + num(t.rank->mean) + "," + num(t.rank->sd) + "," + num(t.rank->p_increase) +
              "," + num(t.rank->p_decrease) + "," + num(t.rank->p) + "," + (t.rank->exact ? "exact" : "normal") + ",";
    else
      text += ",,,,,,,";
    if (t.line)
      text += num(t.line->estimate / t.line_scale) + "," + num(t.line->ci95 / t.line_scale) + "," + num(t.line->df) +
              "," + num(t.line->p) + "," + seeds_text(t.line_seeds) + ",";
    else
      text += ",,,,,";
    if (t.peak)
      text += t.levels[t.peak->at] + "," + num(t.peak->p) + "," + t.levels[t.dip->at] + "," + num(t.dip->p);
    else
      text += ",,,";
    text += "\n";
  }
  return text;
}

std::string differences_csv(const std::string &axis, const std::vector<Trend> &trends) {
  std::string text = "axis,series,measure,from,to,runs_from,runs_to,mean_from,mean_to,difference,ci95_low,ci95_high,"
                     "df,p,resolved,seeds_80\n";
  for (const Trend &t : trends)
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
      const stats::Summary &a = t.cases[i], &b = t.cases[i + 1];
      text += axis + "," + t.series + "," + t.measure + "," + t.levels[i] + "," + t.levels[i + 1] + "," +
              std::to_string(a.n) + "," + std::to_string(b.n) + "," + num(a.mean) + "," + num(b.mean) + "," +
              num(b.mean - a.mean) + ",";
      if (const auto &s = t.steps[i]) {
        const stats::Contrast &d = s->difference;
        text += num(d.estimate - d.ci95) + "," + num(d.estimate + d.ci95) + "," + num(d.df) + "," + num(d.p) + "," +
                (d.p < kAlpha ? "yes" : "no") + "," + seeds_text(s->seeds);
      } else {
        text += ",,,,,";
      }
      text += "\n";
    }
  return text;
}

nlohmann::json optional_json(const std::optional<int> &n) { return n ? nlohmann::json(*n) : nlohmann::json(); }

nlohmann::json trend_json(const Trend &t) {
  nlohmann::json j = {{"series", t.series}, {"measure", t.measure}, {"levels", t.levels},
                      {"runs", t.runs},     {"direction", direction_word(t.direction())},
                      {"test", t.test()},   {"p", t.p()}};
  for (const stats::Summary &s : t.cases) j["cases"].push_back({{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}});
  if (t.rank)
    j["jonckheere_terpstra"] = {{"statistic", t.rank->statistic}, {"mean", t.rank->mean},
                                {"sd", t.rank->sd},               {"p_increase", t.rank->p_increase},
                                {"p_decrease", t.rank->p_decrease}, {"p", t.rank->p},
                                {"method", t.rank->exact ? "exact" : "normal"}};
  if (t.line)
    j["straight_line"] = {{"slope", t.line->estimate / t.line_scale}, {"slope_ci95", t.line->ci95 / t.line_scale},
                          {"df", t.line->df}, {"p", t.line->p}, {"seeds_80", optional_json(t.line_seeds)}};
  if (t.peak) {
    j["peak"] = {{"at", t.levels[t.peak->at]}, {"p", t.peak->p}};
    j["dip"] = {{"at", t.levels[t.dip->at]}, {"p", t.dip->p}};
  }
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    nlohmann::json s = {{"from", t.levels[i]}, {"to", t.levels[i + 1]}};
    if (t.steps[i]) {
      const stats::Contrast &d = t.steps[i]->difference;
      s.update({{"difference", d.estimate}, {"ci95", d.ci95}, {"df", d.df}, {"p", d.p},
                {"seeds_80", optional_json(t.steps[i]->seeds)}});
    }
    j["neighbours"].push_back(s);
  }
  return j;
}

// ---- sentences ----

std::string measure_words(const std::string &m) {
  if (m == "eta") return "η";
  if (m == "t10_percent") return "t10";
  if (m == "largest_mm") return "the largest fragment";
  if (m == "count") return "the number of fragments";
  if (m == "mean_mm") return "the mean fragment size";
  return m;
}
// "The largest fragment" at the start of a sentence; η and t10 stay as they are.
std::string capitalised(std::string s) {
  if (s.rfind("the ", 0) == 0) s[0] = 'T';
  return s;
}
std::string axis_words(const std::string &axis) {
  if (axis == "rpm") return "rotor speed";
  if (axis == "V") return "the aspect ratio V";
  if (axis == "C") return "the face count C";
  return axis;
}
// "1000 rpm", "V = 0.92", "C = 10".
std::string level_words(const std::string &axis, const std::string &level) {
  return axis == "rpm" ? level + " rpm" : axis + " = " + level;
}
// "1000→1100 rpm", "V 0.92→1", "C 10→15".
std::string step_words(const std::string &axis, const std::string &from, const std::string &to) {
  return axis == "rpm" ? from + "→" + to + " rpm" : axis + " " + from + "→" + to;
}
// "shape=1" → "shape 1", "rpm=1000" → "1000 rpm"; "" for a single series.
std::string series_words(const std::string &series) {
  std::string out;
  std::size_t from = 0;
  while (from < series.size()) {
    std::size_t to = series.find(' ', from);
    if (to == std::string::npos) to = series.size();
    const std::string kv = series.substr(from, to - from);
    const std::size_t eq = kv.find('=');
    const std::string k = kv.substr(0, eq), v = eq == std::string::npos ? "" : kv.substr(eq + 1);
    out += (out.empty() ? "" : ", ") + (k == "rpm" ? v + " rpm" : k + " " + v);
    from = to + 1;
  }
  return out;
}
std::string p_words(double p) { return p < 0.001 ? "p < 0.001" : "p = " + p_text(p); }
std::string seeds_words(const std::optional<int> &n) { return n ? std::to_string(*n) : "over 100000"; }
std::string signed_num(double v) { return format("%+.3g", v); }

// "every shape", "every speed", "every series".
std::string every_words(const std::vector<Trend> &ts) {
  const std::string &s = ts.front().series;
  if (s.rfind("shape=", 0) == 0 && s.find(' ') == std::string::npos) return "every shape";
  if (s.rfind("rpm=", 0) == 0 && s.find(' ') == std::string::npos) return "every speed";
  return "every series";
}

std::string trend_sentence(const std::string &axis, const std::vector<Trend> &ts) {
  const std::string what = capitalised(measure_words(ts.front().measure));
  const std::string test = ts.front().rank ? "Jonckheere–Terpstra over the runs" : "Welch straight-line trend over the case means";
  const bool single = ts.size() == 1 && ts.front().series.empty();
  int runs_per_case = 0;
  for (const Trend &t : ts)
    for (const stats::Summary &s : t.cases) runs_per_case = std::max(runs_per_case, s.n);
  const int d0 = ts.front().direction();
  const bool uniform = d0 != 0 && std::all_of(ts.begin(), ts.end(), [&](const Trend &t) { return t.direction() == d0; });
  double worst = 0.0;
  for (const Trend &t : ts) worst = std::max(worst, t.p());
  if (uniform)
    return what + " " + direction_word(d0) + " with " + axis_words(axis) + (single ? "" : " for " + every_words(ts)) +
           " (" + test + ", " + (single || worst < 0.001 ? p_words(worst) : "p ≤ " + p_text(worst)) + ").";
  std::vector<std::string> parts;
  for (int d : {1, -1}) {
    std::vector<std::string> names;
    for (const Trend &t : ts)
      if (t.direction() == d) names.push_back(series_words(t.series) + " (" + p_words(t.p()) + ")");
    if (!names.empty()) parts.push_back(direction_word(d) + (single ? " " : " for ") + joined(names, ", "));
  }
  std::vector<std::string> open;
  bool seeds = false;
  for (const Trend &t : ts)
    if (t.direction() == 0) {
      open.push_back((single ? "" : series_words(t.series) + " ") + "(" + p_words(t.p()) +
                     (t.line_seeds ? "; about " + seeds_words(t.line_seeds) + " seeds" : "") + ")");
      seeds = seeds || t.line_seeds;
    }
  std::string text = what + " against " + axis_words(axis) + " (" + test + "): " + joined(parts, "; ");
  if (!open.empty())
    text += std::string(parts.empty() ? "" : "; ") + "not resolved with " + std::to_string(runs_per_case) +
            " seeds per case" + (single ? " " : " for ") + joined(open, ", ") +
            (seeds ? " (seeds: per case, to resolve the observed straight-line trend at 80 % power)" : "");
  return text + ".";
}

std::string neighbour_sentence(const std::string &axis, const std::vector<Trend> &ts) {
  std::vector<std::string> resolved;
  std::vector<int> needed;
  int total = 0, unresolvable = 0;
  for (const Trend &t : ts)
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
      if (!t.steps[i]) continue;
      ++total;
      const stats::Contrast &d = t.steps[i]->difference;
      if (d.p < kAlpha) {
        resolved.push_back((t.series.empty() ? "" : series_words(t.series) + ", ") +
                           step_words(axis, t.levels[i], t.levels[i + 1]) + " (" + signed_num(d.estimate) + " ± " +
                           format("%.2g", d.ci95) + ")");
      } else if (t.steps[i]->seeds) {
        needed.push_back(*t.steps[i]->seeds);
      } else {
        ++unresolvable;
      }
    }
  if (total == 0) return "";
  std::string text = "Neighbouring cases (Welch 95 % intervals): " + std::to_string(resolved.size()) + " of " +
                     std::to_string(total) + " differences resolved";
  if (!resolved.empty()) {
    const std::size_t shown = std::min<std::size_t>(resolved.size(), 8);
    text += ": " + joined(std::vector<std::string>(resolved.begin(), resolved.begin() + shown), ", ") +
            (shown < resolved.size() ? format(" and %zu more", resolved.size() - shown) : "");
  }
  if (!needed.empty()) {
    std::sort(needed.begin(), needed.end());
    text += format("; the other %zu would need about %d seeds per case (median; %d to %d) at 80 %% power",
                   needed.size() + unresolvable, needed[needed.size() / 2], needed.front(), needed.back());
    if (unresolvable) text += format(", %d of them over 100000 or no difference at all", unresolvable);
  } else if (unresolvable) {
    text += format("; the other %d show no difference (or need over 100000 seeds)", unresolvable);
  }
  return text + ".";
}

std::string peak_sentence(const std::string &axis, const std::vector<Trend> &ts) {
  std::vector<std::string> found;
  double best = 2.0;
  std::string best_where;
  for (const Trend &t : ts) {
    if (!t.peak) continue;
    using Extremum = std::pair<std::string, stats::Peak>;
    for (const auto &[kind, x] : {Extremum{"peak", *t.peak}, Extremum{"dip", *t.dip}}) {
      const std::string where = level_words(axis, t.levels[x.at]) + (t.series.empty() ? "" : " at " + series_words(t.series));
      if (x.p < kAlpha) found.push_back("a " + kind + " at " + where + " (" + p_words(x.p) + ")");
      if (x.p < best) {
        best = x.p;
        best_where = kind + " at " + where;
      }
    }
  }
  if (best > 1.0) return "";
  const std::string what = measure_words(ts.front().measure);
  if (!found.empty()) return "Inside the range of " + axis + ", " + what + " has " + joined(found, ", ") + ".";
  return "No peak or dip of " + what + " inside the range of " + axis + " is resolved (smallest p = " +
         format("%.2g", best) + ", a " + best_where + ").";
}

// The η cases of every series with the trend and the neighbouring differences.
std::string eta_table(const std::string &axis, const std::vector<Trend> &ts) {
  std::string text = "| series | η per case | trend | slope ± 95 % (per unit of " + axis + ") | seeds for the trend |";
  std::size_t steps = 0;
  for (const Trend &t : ts) steps = std::max(steps, t.steps.size());
  for (std::size_t i = 0; i < steps; ++i) text += format(" step %zu: Δ ± 95 %% (p; seeds) |", i + 1);
  text += "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < steps; ++i) text += "---|";
  text += "\n";
  for (const Trend &t : ts) {
    std::vector<std::string> cells;
    for (std::size_t i = 0; i < t.cases.size(); ++i) cells.push_back(t.levels[i] + ": " + format("%.3f", t.cases[i].mean));
    text += "| " + (t.series.empty() ? "all" : series_words(t.series)) + " | " + joined(cells, ", ") + " | " +
            direction_word(t.direction()) + ", " + p_words(t.p()) + " | " +
            (t.line ? format("%.3g ± %.2g", t.line->estimate / t.line_scale, t.line->ci95 / t.line_scale) : "–") +
            " | " + (t.line ? seeds_words(t.line_seeds) : "–") + " |";
    for (std::size_t i = 0; i < steps; ++i) {
      if (i >= t.steps.size() || !t.steps[i]) {
        text += " – |";
        continue;
      }
      const stats::Contrast &d = t.steps[i]->difference;
      text += " " + t.levels[i] + "→" + t.levels[i + 1] + ": " + signed_num(d.estimate) + " ± " + format("%.2g", d.ci95) +
              " (" + format("%.2g", d.p) + "; " + seeds_words(t.steps[i]->seeds) + ") |";
    }
    text += "\n";
  }
  return text;
}

}  // namespace

std::string p_text(double p) { return format(p >= 0.045 && p < 0.055 ? "%.3g" : "%.2g", p); }

AxisTrends axis_trends(const std::vector<BatchGroup> &groups, const std::string &axis,
                       const std::vector<std::string> &measures) {
  AxisTrends out;
  out.axis = axis;
  const std::vector<Series> series = axis_series(groups, axis);
  std::map<std::string, std::vector<Trend>> by_measure;
  std::vector<Trend> all;
  for (const std::string &m : measures)
    for (const Series &s : series)
      if (auto t = measure_trend(s, axis, m)) {
        by_measure[m].push_back(*t);
        all.push_back(*t);
      }
  out.csv_trends = trends_csv(axis, all);
  out.csv_differences = differences_csv(axis, all);
  out.json = nlohmann::json::array();
  for (const Trend &t : all) out.json.push_back(trend_json(t));
  if (all.empty()) return out;
  out.markdown = "### Against " + axis_words(axis) + "\n\n";
  for (const char *m : {"eta", "t10_percent", "largest_mm", "count"}) {
    const auto it = by_measure.find(m);
    if (it == by_measure.end()) continue;
    out.markdown += "- " + trend_sentence(axis, it->second);
    if (const std::string n = neighbour_sentence(axis, it->second); !n.empty()) out.markdown += " " + n;
    if (axis == "V")
      if (const std::string p = peak_sentence(axis, it->second); !p.empty()) out.markdown += " " + p;
    out.markdown += "\n";
  }
  if (const auto eta = by_measure.find("eta"); eta != by_measure.end())
    out.markdown += "\nη against " + axis + ", per series:\n\n" + eta_table(axis, eta->second);
  return out;
}

nlohmann::json trends_metadata(const std::string &table, const nlohmann::json &about) {
  nlohmann::json j = about;
  j["table"] = table;
  const nlohmann::json common = {
      {"axis", "the parameter the cases are ordered by (rpm, V, C)"},
      {"series", "the other parameters shared by the cases of the series (key=value, space-separated; empty: one series)"},
      {"measure", "the product measure (crush-post batch's names: eta, t10_percent, largest_mm, count, ...)"}};
  if (table.rfind("differences_", 0) == 0) {
    j["columns"] = common;
    j["columns"].update({{"from", "axis value of the earlier case"},
                         {"to", "axis value of the later case"},
                         {"runs_from", "runs of the earlier case"},
                         {"runs_to", "runs of the later case"},
                         {"mean_from", "mean of the earlier case"},
                         {"mean_to", "mean of the later case"},
                         {"difference", "mean_to - mean_from"},
                         {"ci95_low", "lower end of the 95 % Welch interval of the difference"},
                         {"ci95_high", "upper end of the 95 % Welch interval of the difference"},
                         {"df", "Welch-Satterthwaite degrees of freedom"},
                         {"p", "two-sided p of Welch's t-test"},
                         {"resolved", "yes when p < alpha"},
                         {"seeds_80", "seeds per case for 80 % power at the observed difference and standard deviations"}});
  } else {
    j["columns"] = common;
    j["columns"].update(
        {{"cases", "number of cases in the series"},
         {"runs", "runs over all its cases"},
         {"levels", "axis values of the cases, ';'-separated"},
         {"means", "case means, ';'-separated"},
         {"direction", "increases, decreases or not resolved (the deciding test's p < alpha)"},
         {"test", "the deciding trend test: Jonckheere-Terpstra (runs known) or Welch straight line (case means only)"},
         {"p", "two-sided p of the deciding test"},
         {"jt_statistic", "Jonckheere-Terpstra J: pairs of runs in cases i < j whose value rises (ties count 1/2)"},
         {"jt_mean", "null mean of J"},
         {"jt_sd", "null standard deviation of J (tie-corrected)"},
         {"jt_p_increase", "one-sided p of a rise"},
         {"jt_p_decrease", "one-sided p of a fall"},
         {"jt_p", "two-sided p"},
         {"jt_method", "exact (no ties) or normal"},
         {"slope", "least-squares slope of the case means (measure per axis unit)"},
         {"slope_ci95", "half-width of its 95 % Welch interval"},
         {"slope_df", "Satterthwaite degrees of freedom"},
         {"slope_p", "two-sided p of the straight-line contrast"},
         {"slope_seeds_80", "seeds per case for 80 % power at the observed slope and standard deviations"},
         {"peak_at", "inside case most likely a peak"},
         {"peak_p", "p of a peak inside the range"},
         {"dip_at", "inside case most likely a dip"},
         {"dip_p", "p of a dip inside the range"}});
  }
  j["alpha"] = kAlpha;
  j["power"] = kPower;
  j["tests"] = {
      {"trend", "Jonckheere-Terpstra over the runs of the cases in axis order (two-sided; exact null "
                "distribution without ties, normal approximation with the tie-corrected variance otherwise); "
                "without the runs' values (--table) the Welch straight-line contrast over the case means"},
      {"straight_line", "contrast c_i = x_i - mean(x) of the case means, Welch t with Satterthwaite degrees of "
                        "freedom; slope = contrast / sum c_i (x_i - x_1), in measure units per axis unit"},
      {"peak", "intersection-union test: an inside case above both end cases by one-sided Welch t each; "
               "p = (number of inside cases) x the smallest p_k (Bonferroni); dip the same below"},
      {"neighbours", "Welch difference later - earlier case with its 95 % interval and two-sided p"},
      {"seeds_80", "seeds per case at which the two-sided level-0.05 Welch test of the observed difference "
                   "(or straight-line contrast) has 80 % power with the observed standard deviations "
                   "(noncentral t); empty when the difference is 0 or over 100000 are needed"}};
  return j;
}

}  // namespace crush::post
