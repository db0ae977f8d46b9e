// `sphflume claims`: the report's opening table, thesis claim | sphflume's result | verdict, for
// every result of the thesis (report/thesis_claims.toml), from each study's verdict.json; and
// after it every metric the production preset misses, each with what was measured about its
// cause (report/misses.toml), so that no miss can stand in the report without its reason, nor
// an explanation outlive the miss it explains.
#include <toml++/toml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "io/outputs.hpp"
#include "studies/study.hpp"

namespace cli {

namespace {
struct ClaimsArgs {
  std::string claims = "report/thesis_claims.toml", misses = "report/misses.toml", studies = "out/studies", out;
};

// A metric a study misses: "name = value unit (bound tolerance)".
struct Missed {
  std::string study, name, text;
};

// An explanation of misses (report/misses.toml): the metrics of `study` whose names contain
// `metric`, why they miss (`why`, with the numbers that show it) and what was tried.
struct Explanation {
  std::string study, metric, why, tried;
  std::vector<Missed> covers;
};

struct Row {
  std::string thesis, study, result, verdict;
  std::vector<std::string> others;  // the other schemes' verdicts, where the study measures them
  bool fourtakas_measured = false;  // the study runs the earlier production preset itself
  std::string before;               // the claim's verdict with the earlier production preset, as measured then
};

// Every study's verdict.json under the studies directory, by study, read once.
using Verdicts = std::map<std::string, nlohmann::json>;
Verdicts read_verdicts(const std::string& studies_dir) {
  Verdicts out;
  if (std::filesystem::is_directory(studies_dir))
    for (const auto& d : std::filesystem::directory_iterator(studies_dir))
      if (std::ifstream in(d.path() / "verdict.json"); in) out[d.path().filename().string()] = nlohmann::json::parse(in);
  return out;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string metric_text(const nlohmann::json& m) {
  std::string unit = m.value("unit", std::string());
  return m.value("name", std::string()) + " = " + number_text(m.value("value", 0.0)) + (unit.empty() ? "" : " " + unit) +
         " (bound " + number_text(m.value("tolerance", 0.0)) + ")";
}

// A comparison's verdict from the words of its finding: the studies state each comparison with
// the thesis as holding, not holding, or undecided (the gap within the reproducibility of the
// measurement), or say that the form cannot judge it. Empty when the finding says none of these.
std::string verdict_of_finding(const std::string& text) {
  const auto says = [&](const char* words) { return text.find(words) != std::string::npos; };
  if (says("cannot judge")) return "cannot judge";
  if (says("do not decide") || says("not distinguished")) return "undecided";
  if (says("does not hold")) return "does not hold";
  if (says("holds")) return "holds";
  return "";
}

// Which scheme a metric measures, from its name: the thesis's (kept to reproduce the thesis),
// the earlier production preset (fourtakas), or else the production preset.
enum Scheme : std::size_t { production, thesis, fourtakas, scheme_count };
const char* const scheme_names[scheme_count] = {"production preset", "thesis preset", "fourtakas preset"};
Scheme scheme_of(const std::string& metric_name) {
  if (metric_name.find("thesis") != std::string::npos) return thesis;
  if (metric_name.find("fourtakas") != std::string::npos) return fourtakas;
  return production;
}

// The claim's row from its study's verdict: the verdict of the production preset's metrics (or,
// where the study measures only the thesis's scheme, of its), the other schemes' beside it.
Row row_of(const toml::table& claim, const Verdicts& verdicts) {
  Row r{claim["thesis"].value_or(std::string()), claim["study"].value_or(std::string()), "", "", {},
        false, claim["before"].value_or(std::string())};
  // `metrics`: a part of the names of the claim's metrics, or a list of parts a name must all contain.
  std::vector<std::string> parts;
  if (const toml::array* list = claim["metrics"].as_array())
    for (const toml::node& p : *list) parts.push_back(p.value_or(std::string()));
  else
    parts.push_back(claim["metrics"].value_or(std::string()));
  const std::string finding = claim["finding"].value_or(std::string());
  const bool judged_by_finding = claim["judge"].value_or(std::string()) == "finding";
  const auto found = verdicts.find(r.study);
  if (found == verdicts.end()) {
    r.result = "the study has not run (make study-" + r.study + ")";
    r.verdict = "not run";
    return r;
  }
  const nlohmann::json& v = found->second;
  struct Tally {
    int matched = 0, passed = 0;
    std::string worst;
    std::string verdict() const { return matched == 0 ? "no metric" : passed == matched ? "meets" : "misses"; }
    std::string counts() const { return std::to_string(passed) + " of " + std::to_string(matched) + " metrics within tolerance"; }
  };
  Tally tally[scheme_count];
  for (const auto& m : v["metrics"]) {
    const std::string name = m.value("name", std::string());
    if (!std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return name.find(p) != std::string::npos; })) continue;
    Tally& t = tally[scheme_of(name)];
    ++t.matched;
    const bool pass = m.value("pass", false);
    t.passed += pass ? 1 : 0;
    if (!pass && t.worst.empty()) t.worst = metric_text(m);
  }
  std::size_t primary = 0;
  while (primary + 1 < scheme_count && tally[primary].matched == 0) ++primary;
  std::ostringstream s;
  if (primary != production) s << scheme_names[primary] << ": ";
  s << tally[primary].counts();
  if (!tally[primary].worst.empty()) s << "; misses: " << tally[primary].worst;
  std::string quoted;
  if (!finding.empty())
    for (const auto& f : v["findings"]) {
      const std::string text = f.get<std::string>();
      if (text.find(finding) == std::string::npos) continue;
      quoted = text;
      s << ". " << (text.size() > 260 ? text.substr(0, 257) + "..." : text);
      break;
    }
  r.result = s.str();
  if (judged_by_finding) {
    r.verdict = verdict_of_finding(quoted);
    if (r.verdict.empty()) r.verdict = quoted.empty() ? "no finding" : "no verdict in the finding";
  } else {
    r.verdict = tally[primary].verdict();
  }
  if (v.value("form", std::string("standard")) != "standard") r.verdict += " (" + v.value("form", std::string()) + " form)";
  for (std::size_t k = primary + 1; k < scheme_count; ++k)
    if (tally[k].matched > 0)
      r.others.push_back(std::string(scheme_names[k]) + ": " + tally[k].verdict() + " (" + tally[k].counts() + ")");
  r.fourtakas_measured = tally[fourtakas].matched > 0;
  return r;
}

// Every production metric that misses, in the studies' alphabetical order.
std::vector<Missed> missed_metrics(const Verdicts& verdicts) {
  std::vector<Missed> out;
  for (const auto& [dir, v] : verdicts) {
    const std::string study = v.value("study", dir);
    for (const auto& m : v["metrics"]) {
      const std::string name = m.value("name", std::string());
      if (!m.value("pass", false) && scheme_of(name) == production) out.push_back({study, name, metric_text(m)});
    }
  }
  return out;
}

// Reads report/misses.toml; a malformed entry is refused naming its line and key.
std::vector<Explanation> read_explanations(const std::string& file) {
  const toml::table root = toml::parse_file(file);
  std::vector<Explanation> out;
  const toml::array* entries = root["miss"].as_array();
  if (!entries) return out;
  for (const toml::node& n : *entries) {
    const toml::table* t = n.as_table();
    const auto line = [&](const toml::node& at) { return file + ":" + std::to_string(at.source().begin.line) + ": "; };
    if (!t) throw std::runtime_error(line(n) + "expected [[miss]] tables");
    Explanation e;
    for (const auto& [key, value] : *t) {
      const std::optional<std::string> text = value.value<std::string>();
      if (!text || text->empty()) throw std::runtime_error(line(value) + "key 'miss." + std::string(key.str()) + "': expected a non-empty string");
      if (key == "study") e.study = *text;
      else if (key == "metric") e.metric = *text;
      else if (key == "why") e.why = *text;
      else if (key == "tried") e.tried = *text;
      else throw std::runtime_error(line(value) + "key 'miss." + std::string(key.str()) + "': unknown key (study, metric, why, tried)");
    }
    for (const char* required : {"study", "metric", "why"})
      if (!t->contains(required)) throw std::runtime_error(line(n) + "key 'miss." + required + "': missing");
    out.push_back(e);
  }
  return out;
}

// Each miss goes to the first explanation that covers it; those no explanation covers are returned.
std::vector<Missed> assign(std::vector<Explanation>& explanations, const std::vector<Missed>& missed) {
  std::vector<Missed> unexplained;
  for (const Missed& m : missed) {
    Explanation* e = nullptr;
    for (auto& x : explanations)
      if (x.study == m.study && m.name.find(x.metric) != std::string::npos) { e = &x; break; }
    if (e) e->covers.push_back(m);
    else unexplained.push_back(m);
  }
  return unexplained;
}

// What an explanation covers, in a sentence: up to three metrics, then how many more.
std::string covered_text(const Explanation& e) {
  std::string s;
  for (std::size_t i = 0; i < e.covers.size() && i < 3; ++i) s += (i ? "; " : "") + e.covers[i].text;
  if (e.covers.size() > 3) s += "; and " + std::to_string(e.covers.size() - 3) + " more of the same kind";
  return s;
}

// A study's name in typewriter type, breakable after its hyphens (narrow table columns).
std::string tex_study(const std::string& name) {
  std::string out;
  for (char ch : studies::tex_escape(name)) out += ch == '-' ? std::string("-\\allowbreak{}") : std::string(1, ch);
  return "\\texttt{" + out + "}";
}

std::string tex_misses(const std::vector<Explanation>& explanations, const std::vector<Missed>& unexplained) {
  std::ostringstream t;
  t << "\\section*{What the production preset misses, and why}\n"
       "Every metric of the studies above that the production preset misses, with what was measured about its cause "
       "and what was tried (report/misses.toml); a miss with no measured cause is marked so. Misses of the thesis's "
       "own scheme and of the earlier production preset are in the table above and in each study's section.\n\n"
       "{\\small\\begin{longtable}{>{\\raggedright\\arraybackslash}p{2.3cm}>{\\raggedright\\arraybackslash}p{5.2cm}"
       ">{\\raggedright\\arraybackslash}p{8.2cm}}\n\\toprule\nstudy & what misses & why, and what was tried\\\\\n"
       "\\midrule\\endhead\n";
  for (const Explanation& e : explanations) {
    if (e.covers.empty()) continue;
    t << tex_study(e.study) << " & " << studies::tex_escape(covered_text(e)) << " & "
      << studies::tex_escape(e.why) << (e.tried.empty() ? "" : " Tried: " + studies::tex_escape(e.tried)) << "\\\\\n";
  }
  for (const Missed& m : unexplained)
    t << tex_study(m.study) << " & " << studies::tex_escape(m.text)
      << " & \\textbf{no measured cause yet}\\\\\n";
  t << "\\bottomrule\n\\end{longtable}}\n";
  return t.str();
}

// The other schemes' verdicts, and the earlier production preset's as measured then (where the
// study no longer runs it), in a sentence.
std::string beside_text(const Row& r) {
  std::string s;
  for (const std::string& o : r.others) s += (s.empty() ? "" : "; ") + o;
  if (!r.before.empty() && !r.fourtakas_measured) s += (s.empty() ? "" : "; ") + std::string("earlier production preset: ") + r.before;
  return s;
}

std::string tex_table(const std::vector<Row>& rows) {
  std::ostringstream t;
  t << "% generated by sphflume claims from report/thesis_claims.toml and out/studies/*/verdict.json\n"
       "\\section*{The thesis's results and sphflume's}\n"
       "Each result of the thesis, the study that tests it, what sphflume's production preset measured and the verdict "
       "against the tolerance the study states (section of each study below); beside it the verdicts of the thesis's "
       "own scheme where the study runs it, and of the earlier production preset (\\texttt{fourtakas}, the production "
       "preset until 2026-12-17): measured in the same run where the study still runs it, else as measured with it "
       "then, dated.\n\n"
       "{\\small\\begin{longtable}{>{\\raggedright\\arraybackslash}p{3.4cm}>{\\raggedright\\arraybackslash}p{7.0cm}"
       ">{\\raggedright\\arraybackslash}p{1.5cm}>{\\raggedright\\arraybackslash}p{4.0cm}}\n\\toprule\n"
       "thesis claim & sphflume's result & verdict & the thesis's scheme; the earlier preset\\\\\n"
       "\\midrule\\endhead\n";
  for (const Row& r : rows)
    t << studies::tex_escape(r.thesis) << " (" << tex_study(r.study) << ") & "
      << studies::tex_escape(r.result) << " & "
      << (r.verdict == "meets" || r.verdict == "holds" ? r.verdict : "\\textbf{" + studies::tex_escape(r.verdict) + "}")
      << " & " << studies::tex_escape(beside_text(r)) << "\\\\\n";
  t << "\\bottomrule\n\\end{longtable}}\n";
  return t.str();
}
}  // namespace

Action add_claims_command(CLI::App& app) {
  auto a = std::make_shared<ClaimsArgs>();
  CLI::App* c = app.add_subcommand("claims", "The thesis's results against sphflume's: one row per claim "
                                             "(report/thesis_claims.toml) from each study's verdict.json");
  c->add_option("--claims", a->claims, "The claims file (default report/thesis_claims.toml)");
  c->add_option("--studies", a->studies, "Where the studies wrote their verdicts (default out/studies)");
  c->add_option("--misses", a->misses,
                "What was measured about each miss of the production preset (default report/misses.toml; "
                "without it every miss reads 'no measured cause yet')");
  c->add_option("--out", a->out, "Also write the tables as LaTeX to this file (the report's opening tables)");
  return [a, c]() -> int {
    toml::table root;
    try {
      root = toml::parse_file(a->claims);
    } catch (const toml::parse_error& e) {
      std::cerr << "sphflume claims: " << a->claims << ":" << e.source().begin.line << ": " << e.description() << "\n";
      return exit_bad_input;
    }
    const toml::array* claims = root["claim"].as_array();
    if (!claims || !claims->is_array_of_tables()) {
      std::cerr << "sphflume claims: " << a->claims << ": expected [[claim]] tables\n";
      return exit_bad_input;
    }
    const Verdicts verdicts = read_verdicts(a->studies);
    std::vector<Row> rows;
    for (const toml::node& n : *claims) rows.push_back(row_of(*n.as_table(), verdicts));
    for (const Row& r : rows) {
      std::printf("%-9s %-22s %s\n          %s\n", r.verdict.c_str(), r.study.c_str(), r.thesis.c_str(), r.result.c_str());
      if (const std::string b = beside_text(r); !b.empty()) std::printf("          beside: %s\n", b.c_str());
    }

    std::vector<Explanation> explanations;
    const bool misses_given = c->count("--misses") > 0;
    if (misses_given || std::filesystem::exists(a->misses)) {
      try {
        explanations = read_explanations(a->misses);
      } catch (const toml::parse_error& e) {
        std::cerr << "sphflume claims: " << a->misses << ":" << e.source().begin.line << ": " << e.description() << "\n";
        return exit_bad_input;
      } catch (const std::exception& e) {
        std::cerr << "sphflume claims: " << e.what() << "\n";
        return exit_bad_input;
      }
    }
    const std::vector<Missed> unexplained = assign(explanations, missed_metrics(verdicts));
    std::printf("\nWhat the production preset misses, and why:\n");
    for (const Explanation& e : explanations)
      if (!e.covers.empty())
        std::printf("  %-22s %s\n          why: %s%s%s\n", e.study.c_str(), covered_text(e).c_str(), e.why.c_str(),
                    e.tried.empty() ? "" : " Tried: ", e.tried.c_str());
    for (const Missed& m : unexplained) std::printf("  %-22s %s\n          why: no measured cause yet\n", m.study.c_str(), m.text.c_str());

    if (!a->out.empty()) {
      std::filesystem::create_directories(std::filesystem::path(a->out).parent_path());
      io::write_text_atomically(a->out, tex_table(rows) + tex_misses(explanations, unexplained));
    }
    return exit_ok;
  };
}

}  // namespace cli
