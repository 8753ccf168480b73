// The table of the protocol benchmark (tools/bench/protocol_bench.sh): run
// time against error for every protocol variant of every benchmark scene,
// from the benchmark store's database.
//
//   protocol_table RESULTS_SQLITE CSV_OUT    (the markdown table on stdout)
//
// The benchmark's campaigns are named "<scene>:<variant>"; the variant
// "reference" is the converged reference and "thesis" the thesis protocol,
// all on the same placements (one seed, the same replicates). The error of
// a variant in a quantity is the mean of its paired differences from the
// reference over the replicates both finished, with the 95 % t interval
// (Student 1908); its error bound is the larger end of that interval in
// absolute value, the worst error the replicates do not rule out. Three
// verdicts per variant, over every quantity:
//   within_thesis_bound  its bound is no larger than the thesis protocol's;
//   no_detected_bias     every interval contains 0;
//   same_as_thesis       every interval of its paired differences from the
//                        thesis protocol contains 0: the replicates show no
//                        difference between the two protocols' ensemble
//                        means, so none between their errors either.
// The speed-up is given in wall time and in CPU time (single-rank stages:
// the CPU time is the work, and does not grow when other processes share
// the cores).
// The first is strict beyond reach for any protocol whose trajectory leaves
// the thesis's: the reference runs the thesis's own trajectory on past its
// exit, so the thesis's differences from it are near zero, while any other
// path reaches another of the many jammed states of the same placement
// (docs/performance.md says what this means for choosing a protocol).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pipeline/sqlite_connection.h"
#include "stages/physics/ensemble_statistics.h"

namespace {

using ppipe::pipeline::SqliteConnection;

// The quantities compared with the reference: (stage, result name).
struct Quantity {
  std::string label, stage, name;
};
const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"phi", "compress", "phi"},
      {"Z", "compress", "Z"},
      {"Z_nr", "compress", "Z_nr"},
      {"rattler_fraction", "compress", "rattler_fraction"},
      {"phi_adhered", "adhere", "phi"},
      {"Z_adhered", "adhere", "Z"},
      {"Z_nr_adhered", "adhere", "Z_nr"},
      {"zero_contact_fraction", "adhere", "zero_contact_fraction"},
  };
  return q;
}
const char* const kCoordination = "coordination_max_pair";

struct Error {
  std::size_t count = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double low = mean, high = mean, bound = mean;
};

// replicate -> value
using Values = std::map<int, double>;

Error paired_error(const Values& variant, const Values& reference) {
  std::vector<double> differences;
  for (const auto& [replicate, value] : variant) {
    const auto ref = reference.find(replicate);
    if (ref != reference.end()) differences.push_back(value - ref->second);
  }
  Error e;
  e.count = differences.size();
  if (e.count < 2) return e;
  const auto stats = ppipe::physics::sample_statistics(differences);
  const auto interval = ppipe::physics::mean_confidence_interval(
      stats.mean, stats.standard_deviation, stats.count, 0.95);
  e.mean = stats.mean;
  e.low = interval.low;
  e.high = interval.high;
  e.bound = std::max(std::abs(interval.low), std::abs(interval.high));
  return e;
}

// The mean over the replicates in `only` (the ones the errors are paired
// over, so that costs and errors describe the same runs).
double mean_of(const Values& v, const std::set<int>& only) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& [r, x] : v) {
    if (only.count(r) == 0) continue;
    sum += x;
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(n);
}

struct Campaign {
  // "stage/name" -> replicate -> value
  std::map<std::string, Values> results;
  // (i, j) -> replicate -> Z_ij
  std::map<std::pair<int, int>, Values> coordination;
  std::map<std::string, Values> cpu_seconds;  // stage -> replicate -> CPU s
};

std::map<std::string, Campaign> read_campaigns(SqliteConnection& db) {
  std::map<std::string, Campaign> campaigns;
  auto results = db.prepare(
      "SELECT c.name, s.replicate, r.stage, r.name, r.value FROM results r "
      "JOIN scenes s ON s.scene_id = r.scene_id JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE r.stage IN ('compress', 'adhere') AND c.name LIKE '%:%'");
  while (results.step()) {
    campaigns[results.column_text(0)]
        .results[results.column_text(2) + "/" + results.column_text(3)]
                [static_cast<int>(results.column_int(1))] = results.column_double(4);
  }
  auto matrix = db.prepare(
      "SELECT c.name, s.replicate, m.component_i, m.component_j, m.coordination "
      "FROM coordination_matrix m JOIN scenes s ON s.scene_id = m.scene_id "
      "JOIN campaigns c ON c.campaign_id = s.campaign_id WHERE c.name LIKE '%:%'");
  while (matrix.step()) {
    campaigns[matrix.column_text(0)]
        .coordination[{static_cast<int>(matrix.column_int(2)),
                       static_cast<int>(matrix.column_int(3))}]
                     [static_cast<int>(matrix.column_int(1))] = matrix.column_double(4);
  }
  // The CPU time of the run that computed each object (a scene that found
  // it cached records 0 s).
  auto cpu = db.prepare(
      "SELECT c.name, s.replicate, ss.stage, "
      "  (SELECT max(cpu_seconds) FROM stage_runs x WHERE x.key = ss.key AND x.cache_hit = 0) "
      "FROM scene_stages ss JOIN scenes s ON s.scene_id = ss.scene_id "
      "JOIN campaigns c ON c.campaign_id = s.campaign_id "
      "WHERE ss.stage IN ('compress', 'adhere') AND c.name LIKE '%:%'");
  while (cpu.step()) {
    if (cpu.column_text(3).empty()) continue;  // NULL: not computed yet
    campaigns[cpu.column_text(0)].cpu_seconds[cpu.column_text(2)]
             [static_cast<int>(cpu.column_int(1))] = cpu.column_double(3);
  }
  return campaigns;
}

// The pair of the coordination matrix with the largest error bound.
Error coordination_error(const Campaign& variant, const Campaign& reference) {
  Error worst;
  worst.bound = -1;
  for (const auto& [pair, values] : variant.coordination) {
    const auto ref = reference.coordination.find(pair);
    if (ref == reference.coordination.end()) continue;
    const Error e = paired_error(values, ref->second);
    if (e.count >= 2 && e.bound > worst.bound) worst = e;
  }
  return worst.bound < 0 ? Error{} : worst;
}

std::map<std::string, Error> errors_of(const Campaign& variant, const Campaign& reference) {
  std::map<std::string, Error> errors;
  for (const auto& q : quantities()) {
    const std::string key = q.stage + "/" + q.name;
    const auto v = variant.results.find(key);
    const auto r = reference.results.find(key);
    if (v != variant.results.end() && r != reference.results.end()) {
      errors[q.label] = paired_error(v->second, r->second);
    }
  }
  errors[kCoordination] = coordination_error(variant, reference);
  return errors;
}

double value_mean(const Campaign& c, const std::string& stage, const std::string& name,
                  const std::set<int>& only) {
  const auto it = c.results.find(stage + "/" + name);
  return it == c.results.end() ? std::numeric_limits<double>::quiet_NaN()
                               : mean_of(it->second, only);
}

double cpu_mean(const Campaign& c, const std::string& stage, const std::set<int>& only) {
  const auto it = c.cpu_seconds.find(stage);
  return it == c.cpu_seconds.end() ? std::numeric_limits<double>::quiet_NaN()
                                   : mean_of(it->second, only);
}

// The replicates whose adhesion finished in this campaign and, when there
// is one, in the reference too.
std::set<int> finished_replicates(const Campaign& c, const Campaign* reference) {
  std::set<int> done;
  const auto it = c.results.find("adhere/phi");
  if (it == c.results.end()) return done;
  const Values* ref = nullptr;
  if (reference) {
    const auto r = reference->results.find("adhere/phi");
    if (r != reference->results.end()) ref = &r->second;
  }
  for (const auto& [replicate, value] : it->second) {
    if (!ref || ref->count(replicate)) done.insert(replicate);
  }
  return done;
}

std::string show(double v, const char* format = "{:.3g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("-");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: protocol_table RESULTS_SQLITE CSV_OUT\n";
    return 2;
  }
  SqliteConnection db(argv[1], true);
  const auto campaigns = read_campaigns(db);
  std::map<std::string, std::vector<std::string>> variants_of;  // scene -> variants
  for (const auto& [name, c] : campaigns) {
    const auto colon = name.find(':');
    variants_of[name.substr(0, colon)].push_back(name.substr(colon + 1));
  }

  std::vector<std::string> labels;
  for (const auto& q : quantities()) labels.push_back(q.label);
  labels.push_back(kCoordination);

  std::ofstream csv(argv[2]);
  csv << "scene,variant,replicates,compress_wall_s,adhere_wall_s,compress_cpu_s,adhere_cpu_s,"
         "compress_steps,adhere_steps,compress_atom_steps_per_s,adhere_atom_steps_per_s,"
         "speedup_vs_thesis,cpu_speedup_vs_thesis";
  for (const auto& l : labels) csv << "," << l << "_error," << l << "_low," << l << "_high";
  csv << ",within_thesis_bound,no_detected_bias,same_as_thesis\n";

  std::cout << "| scene | variant | n | compress s | adhere s | CPU s (c + a) | speed-up, wall | "
               "speed-up, CPU | steps (c / a) |";
  for (const auto& l : labels) std::cout << " " << l << " |";
  std::cout << " within thesis bound | no detected bias | same as thesis |\n"
               "|---|---|---|---|---|---|---|---|---|";
  for (std::size_t k = 0; k <= labels.size() + 2; ++k) std::cout << "---|";
  std::cout << "\n";

  for (const auto& [scene, variants] : variants_of) {
    const auto ref = campaigns.find(scene + ":reference");
    const auto thesis = campaigns.find(scene + ":thesis");
    std::map<std::string, Error> bar;
    if (ref != campaigns.end() && thesis != campaigns.end()) {
      bar = errors_of(thesis->second, ref->second);
    }
    const Campaign* reference = ref == campaigns.end() ? nullptr : &ref->second;
    double thesis_wall = std::numeric_limits<double>::quiet_NaN();
    double thesis_cpu = thesis_wall;
    if (thesis != campaigns.end()) {
      const auto paired = finished_replicates(thesis->second, reference);
      thesis_wall = value_mean(thesis->second, "compress", "wall_seconds", paired) +
                    value_mean(thesis->second, "adhere", "wall_seconds", paired);
      thesis_cpu = cpu_mean(thesis->second, "compress", paired) +
                   cpu_mean(thesis->second, "adhere", paired);
    }
    for (const auto& variant : variants) {
      const Campaign& c = campaigns.at(scene + ":" + variant);
      const auto errors = ref == campaigns.end() ? std::map<std::string, Error>{}
                                                 : errors_of(c, ref->second);
      const std::set<int> paired = finished_replicates(c, reference);
      const double compress_wall = value_mean(c, "compress", "wall_seconds", paired);
      const double adhere_wall = value_mean(c, "adhere", "wall_seconds", paired);
      // Over each side's own paired replicates: the same seeds once both
      // campaigns are complete.
      const double speedup = thesis_wall / (compress_wall + adhere_wall);
      const double cpu = cpu_mean(c, "compress", paired) + cpu_mean(c, "adhere", paired);
      const double cpu_speedup = thesis_cpu / cpu;
      const auto from_thesis = thesis == campaigns.end()
                                   ? std::map<std::string, Error>{}
                                   : errors_of(c, thesis->second);
      bool same = !from_thesis.empty() && variant != "reference" && variant != "thesis";
      const std::size_t replicates = paired.size();
      bool within = !bar.empty() && variant != "reference";
      bool unbiased = !errors.empty() && variant != "reference";
      for (const auto& l : labels) {
        const auto e = errors.find(l);
        const auto b = bar.find(l);
        if (e == errors.end() || b == bar.end() || !(e->second.bound <= b->second.bound)) {
          within = false;
        }
        if (e == errors.end() || !(e->second.low <= 0.0 && e->second.high >= 0.0)) {
          unbiased = false;
        }
        const auto t = from_thesis.find(l);
        if (t == from_thesis.end() || !(t->second.low <= 0.0 && t->second.high >= 0.0)) {
          same = false;
        }
      }
      csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}", scene, variant, replicates,
                         compress_wall, adhere_wall, cpu_mean(c, "compress", paired),
                         cpu_mean(c, "adhere", paired), value_mean(c, "compress", "steps", paired),
                         value_mean(c, "adhere", "steps", paired),
                         value_mean(c, "compress", "atom_steps_per_second", paired),
                         value_mean(c, "adhere", "atom_steps_per_second", paired), speedup,
                         cpu_speedup);
      std::cout << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} / {} |", scene,
                               variant, replicates, show(compress_wall, "{:.1f}"),
                               show(adhere_wall, "{:.1f}"), show(cpu, "{:.1f}"),
                               show(speedup, "{:.2f}"), show(cpu_speedup, "{:.2f}"),
                               show(value_mean(c, "compress", "steps", paired), "{:.0f}"),
                               show(value_mean(c, "adhere", "steps", paired), "{:.0f}"));
      for (const auto& l : labels) {
        const auto e = errors.find(l);
        const Error err = e == errors.end() ? Error{} : e->second;
        csv << fmt::format(",{},{},{}", err.mean, err.low, err.high);
        std::cout << " " << (variant == "reference" ? "0" : show(err.mean, "{:+.2g}")) << " ["
                  << show(err.low, "{:.2g}") << ", " << show(err.high, "{:.2g}") << "] |";
      }
      csv << "," << (within ? 1 : 0) << "," << (unbiased ? 1 : 0) << "," << (same ? 1 : 0)
          << "\n";
      const bool ref = variant == "reference";
      const bool base = ref || variant == "thesis";
      std::cout << " " << (ref ? "" : within ? "yes" : "no") << " | "
                << (ref ? "" : unbiased ? "yes" : "no") << " | "
                << (base ? "" : same ? "yes" : "no") << " |\n";
    }
  }
  return 0;
}
