// The classifier of the numerical stress suite (tools/bench/stress/run.sh,
// docs/stability.md, "The numerical stress suite"): reads the suite's store
// (the database and the stored artifacts) and puts every run into one class.
//
//   stress_check [--mutate K] STORE CASES_TSV TABLE_MD TABLE_CSV
//
// --mutate K (1-6) changes what is read, in memory, so that invariant K
// must fail on every finished scene it applies to (5: scenes with more than
// one component): it shows that each check can fail. The store is not
// touched.
//
// CASES_TSV has one line per case the script ran, tab-separated:
//   case  axis  value  campaign  exit_code  note
// note is "refused: <message>" when `ppipe run` refused the recipe before
// planning (exit code 2), "timeout" when the campaign reached its wall-time
// limit, else "-".
//
// Classes:
//   converged  every stage finished and every invariant below holds;
//   caught     a stage was recorded as physically invalid (stage_runs status
//              'invalid') with its reason, or the recipe was refused at plan
//              time with a message;
//   defect     a stage 'failed' (crash, LAMMPS error not taken for physics),
//              the wall-time limit, no scene where one was expected, or a
//              finished result that breaks an invariant.
// Invariants of a finished scene:
//   1. sample, place, compress and adhere hold the same particles: count,
//      diameters and components, in the same order; per-component counts
//      agree with sample's results;
//   2. every stage's phi is in (0, 1), and packing's phi is (pi/6) sum d^3 /
//      det H of the packing it read;
//   3. the Voronoi cell volumes add up to det H (relative 1e-9, the
//      tessellation stage's own limit);
//   4. no contact's relative overlap (overlap / smaller radius) exceeds the
//      stage's max_relative_overlap, in compress's and adhere's final state;
//   5. N_i Z_ij = N_j Z_ji in the coordination matrix (relative 1e-12);
//   6. every particle's contact count, the stages' contact totals and the
//      coordination matrix's M_ij equal a brute-force recount: every pair,
//      every periodic image within reach, in the triclinic cell, a contact
//      where the centre distance is below (d_i + d_j) / 2 (docs/geometry.md).
// The recount is written out here on purpose, without geometry::find_contacts,
// so that it checks the project's search rather than repeating it.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "pipeline/sqlite_connection.h"
#include "store/content_store.h"
#include "store/hdf5_artifact.h"

namespace {

namespace fs = std::filesystem;
using ppipe::pipeline::SqliteConnection;
using ppipe::store::Hdf5Reader;

constexpr double kPi = 3.14159265358979323846;

// The invariant whose input --mutate breaks (0: none).
int mutate = 0;

struct Case {
  std::string id, axis, value, campaign, exit_code, note;
};

struct Row {
  std::string case_id, axis, value, campaign;
  std::int64_t scene_id = 0;
  std::string label, klass, reason, measured;
};

std::vector<Case> read_cases(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, '\t')) fields.push_back(field);
    if (fields.size() < 6) throw std::runtime_error("short line in " + file.string() + ": " + line);
    cases.push_back({fields[0], fields[1], fields[2], fields[3], fields[4], fields[5]});
  }
  return cases;
}

// The particles of a packing, as particles.h5 (or sample.h5) holds them.
struct Packing {
  std::vector<double> positions;  // N x 3
  std::vector<double> diameters;
  std::vector<std::int32_t> components;
  std::array<double, 9> h{};  // row-major, upper triangular
  double volume() const { return h[0] * h[4] * h[8]; }
};

Packing read_packing(const fs::path& file) {
  Hdf5Reader reader(file);
  Packing p;
  p.positions = reader.read_doubles("particles/positions");
  p.diameters = reader.read_doubles("particles/diameters");
  p.components = reader.read_ints("particles/components");
  const auto h = reader.read_doubles("box/H");
  if (h.size() != 9) throw std::runtime_error(file.string() + ": box/H is not 3 x 3");
  std::copy(h.begin(), h.end(), p.h.begin());
  return p;
}

// Brute-force contacts: per-particle counts, per-component-pair totals, the
// largest relative overlap.
struct Recount {
  std::vector<std::int64_t> per_particle;
  std::map<std::pair<int, int>, std::int64_t> per_components;  // (min, max) component
  std::int64_t total = 0;
  double max_relative_overlap = 0.0;
};

Recount recount_contacts(const Packing& p) {
  const std::size_t n = p.diameters.size();
  const auto& h = p.h;
  const std::vector<double>& diameters = p.diameters;
  // Fractional coordinates by back substitution: r = H s.
  std::vector<std::array<double, 3>> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.positions[3 * i], y = p.positions[3 * i + 1], z = p.positions[3 * i + 2];
    const double s2 = z / h[8];
    const double s1 = (y - h[5] * s2) / h[4];
    const double s0 = (x - h[1] * s1 - h[2] * s2) / h[0];
    s[i] = {s0, s1, s2};
  }
  // Perpendicular widths: V / |b x c|, V / |c x a|, V / |a x b|.
  const std::array<double, 3> a{h[0], 0, 0}, b{h[1], h[4], 0}, c{h[2], h[5], h[8]};
  auto cross_norm = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                 z = u[0] * v[1] - u[1] * v[0];
    return std::sqrt(x * x + y * y + z * z);
  };
  const double volume = p.volume();
  const std::array<double, 3> width{volume / cross_norm(b, c), volume / cross_norm(c, a),
                                    volume / cross_norm(a, b)};
  const double reach = *std::max_element(diameters.begin(), diameters.end());
  std::array<int, 3> m{};
  for (int k = 0; k < 3; ++k) m[k] = static_cast<int>(std::ceil(reach / width[k])) + 1;

  Recount r;
  r.per_particle.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j < n; ++j) {
      const double cut = 0.5 * (diameters[i] + diameters[j]);
      std::array<double, 3> ds{};
      for (int k = 0; k < 3; ++k) {
        ds[k] = s[j][k] - s[i][k];
        ds[k] -= std::round(ds[k]);
      }
      for (int n0 = -m[0]; n0 <= m[0]; ++n0) {
        for (int n1 = -m[1]; n1 <= m[1]; ++n1) {
          for (int n2 = -m[2]; n2 <= m[2]; ++n2) {
            if (i == j) {
              // A sphere and its own image: n and -n are one contact; keep
              // the lexicographically positive n.
              const bool positive = n0 > 0 || (n0 == 0 && (n1 > 0 || (n1 == 0 && n2 > 0)));
              if (!positive) continue;
            }
            const double f0 = ds[0] + n0, f1 = ds[1] + n1, f2 = ds[2] + n2;
            const double x = h[0] * f0 + h[1] * f1 + h[2] * f2;
            const double y = h[4] * f1 + h[5] * f2;
            const double z = h[8] * f2;
            const double distance = std::sqrt(x * x + y * y + z * z);
            if (!(distance < cut)) continue;
            ++r.per_particle[i];
            ++r.per_particle[j];
            ++r.total;
            const int ci = p.components[i], cj = p.components[j];
            ++r.per_components[{std::min(ci, cj), std::max(ci, cj)}];
            const double smaller_radius = 0.5 * std::min(diameters[i], diameters[j]);
            r.max_relative_overlap = std::max(r.max_relative_overlap, (cut - distance) / smaller_radius);
          }
        }
      }
    }
  }
  if (mutate == 6) {
    ++r.per_particle[0];
    ++r.total;
  }
  return r;
}

bool same_ratio(double x, double y, double relative) {
  return std::abs(x - y) <= relative * std::max(std::abs(x), std::abs(y));
}

class SceneChecker {
 public:
  SceneChecker(SqliteConnection& db, fs::path store) : db_(db), store_(std::move(store)) {}
  SqliteConnection& db() { return db_; }

  // The largest tilt factor over its edge (|xy|/lx, |xz|/lx, |yz|/ly) of a
  // LAMMPS stage's final cell among the scenes checked, and its scene.
  double largest_tilt = 0.0;
  std::int64_t largest_tilt_scene = 0;

  // Empty when every invariant holds, else the first that does not.
  std::string check(std::int64_t scene_id, const nlohmann::json& params) {
    scene_ = scene_id;
    keys_.clear();
    auto stages = db_.prepare("SELECT stage, key FROM scene_stages WHERE scene_id = ?");
    stages.bind(1, scene_id);
    while (stages.step()) keys_[stages.column_text(0)] = stages.column_text(1);
    try {
      return check_all(params);
    } catch (const std::exception& e) {
      return std::string("could not read a result: ") + e.what();
    }
  }

 private:
  fs::path object(const std::string& stage) const {
    return ppipe::store::ContentStore::object_dir(store_, keys_.at(stage));
  }
  bool has(const std::string& stage) const { return keys_.count(stage) != 0; }

  std::optional<double> result(const std::string& stage, const std::string& name) {
    auto q = db_.prepare("SELECT value FROM results WHERE scene_id = ? AND stage = ? AND name = ?");
    q.bind(1, scene_).bind(2, stage).bind(3, name);
    if (!q.step()) return std::nullopt;
    return q.column_double(0);
  }

  std::string check_all(const nlohmann::json& params) {
    if (!has("sample")) return "no sample result";
    Hdf5Reader sample(object("sample") / "sample.h5");
    const auto diameters = sample.read_doubles("diameters");
    const auto components = sample.read_ints("components");
    const std::size_t n = diameters.size();
    if (n == 0 || components.size() != n) return "1: sample holds no particles or mismatched arrays";

    // 1. Per-component counts against sample's own results.
    std::map<int, std::int64_t> per_component;
    for (const auto c : components) ++per_component[c];
    auto counts = db_.prepare(
        "SELECT component, value FROM component_results WHERE scene_id = ? AND stage = 'sample' "
        "AND name = 'n'");
    counts.bind(1, scene_);
    while (counts.step()) {
      const auto c = static_cast<int>(counts.column_int(0));
      if (per_component[c] != static_cast<std::int64_t>(counts.column_double(1))) {
        return fmt::format("1: sample reports {} particles of component {}, its file holds {}",
                           counts.column_double(1), c, per_component[c]);
      }
    }

    std::map<std::string, Packing> packings;
    for (const char* stage : {"place", "compress", "adhere"}) {
      if (!has(stage)) continue;
      Packing p = read_packing(object(stage) / "particles.h5");
      if (mutate == 1) p.components[0] += 1;
      if (mutate == 2) {
        for (const int k : {0, 4, 8}) p.h[k] *= 0.01;
      }
      if (p.diameters != diameters || p.components != components || p.positions.size() != 3 * n) {
        return fmt::format("1: {} holds {} particles (sample {}) or other diameters or components",
                           stage, p.diameters.size(), n);
      }
      // 2. phi of the stage, recomputed and as reported.
      double solid = 0.0;
      for (const double d : p.diameters) solid += d * d * d;
      const double phi = kPi / 6.0 * solid / p.volume();
      if (!(phi > 0.0 && phi < 1.0)) return fmt::format("2: phi of {} is {}", stage, phi);
      const auto reported = result(stage, stage == std::string("place") ? "phi0" : "phi");
      if (!reported || !(*reported > 0.0 && *reported < 1.0) || !same_ratio(*reported, phi, 1e-9)) {
        return fmt::format("2: {} reports phi {}, its particles give {}", stage,
                           reported ? *reported : NAN, phi);
      }
      if (stage != std::string("place")) {
        const double tilt = std::max({std::abs(p.h[1]) / p.h[0], std::abs(p.h[2]) / p.h[0],
                                      std::abs(p.h[5]) / p.h[4]});
        if (tilt > largest_tilt) {
          largest_tilt = tilt;
          largest_tilt_scene = scene_;
        }
      }
      packings.emplace(stage, std::move(p));
    }

    // 4 and 6 on the LAMMPS stages' final states.
    std::map<std::string, Recount> recounts;
    for (const char* stage : {"compress", "adhere"}) {
      if (!packings.count(stage)) continue;
      const Recount r = recount_contacts(packings.at(stage));
      const std::string section = stage == std::string("compress") ? "compression" : "adhesion";
      double limit = params.at(section).at("max_relative_overlap").get<double>();
      if (mutate == 4) limit = 0.0;
      if (r.max_relative_overlap > limit) {
        return fmt::format("4: {} ended with relative overlap {:.4g} above its limit {:.4g}", stage,
                           r.max_relative_overlap, limit);
      }
      const auto contacts = result(stage, "contacts");
      if (!contacts || static_cast<std::int64_t>(*contacts) != r.total) {
        return fmt::format("6: {} reports {} contacts, the recount finds {}", stage,
                           contacts ? *contacts : NAN, r.total);
      }
      // An overlap is a difference of nearly equal lengths: positions of
      // magnitude L carry round-off of about 1e-16 L into it whatever its
      // size, so a tiny overlap is compared with an absolute margin too.
      const auto overlap = result(stage, "max_relative_overlap");
      if (!overlap || !(std::abs(*overlap - r.max_relative_overlap) <=
                        1e-9 * r.max_relative_overlap + 1e-12)) {
        return fmt::format("6: {} reports max_relative_overlap {}, the recount {}", stage,
                           overlap ? *overlap : NAN, r.max_relative_overlap);
      }
      recounts.emplace(stage, r);
    }

    // The packing the analyses read: adhere's when it ran, else compress's.
    const std::string final_stage = has("adhere") ? "adhere" : "compress";
    if (!packings.count(final_stage)) return "";
    const Packing& final_packing = packings.at(final_stage);
    const Recount& final_count = recounts.at(final_stage);

    if (has("tessellate")) {
      // 3. Cell volumes against det H.
      Hdf5Reader voronoi(object("tessellate") / "voronoi.h5");
      const auto volumes = voronoi.read_doubles("cells/volume");
      if (volumes.size() != n) return fmt::format("3: {} cells for {} particles", volumes.size(), n);
      double sum = 0.0;
      for (const double v : volumes) sum += v;
      if (mutate == 3) sum *= 1.0 + 1e-8;
      const double error = std::abs(sum - final_packing.volume()) / final_packing.volume();
      if (!(error <= 1e-9)) {
        return fmt::format("3: the cell volumes add up to {} for a cell of {} (relative {:.2e})",
                           sum, final_packing.volume(), error);
      }
    }
    if (has("packing")) {
      // 2 (packing's phi) and 6 (per-particle counts).
      double solid = 0.0;
      for (const double d : final_packing.diameters) solid += d * d * d;
      const double phi = kPi / 6.0 * solid / final_packing.volume();
      const auto reported = result("packing", "phi");
      if (!reported || !same_ratio(*reported, phi, 1e-9)) {
        return fmt::format("2: packing reports phi {}, the final particles give {}",
                           reported ? *reported : NAN, phi);
      }
      Hdf5Reader contacts(object("packing") / "contacts.h5");
      const auto per_particle = contacts.read_ints("particles/contact_count");
      if (per_particle.size() != n) return "6: contacts.h5 holds another particle count";
      for (std::size_t i = 0; i < n; ++i) {
        if (per_particle[i] != final_count.per_particle[i]) {
          return fmt::format("6: particle {} has {} contacts in stage packing, {} in the recount", i,
                             per_particle[i], final_count.per_particle[i]);
        }
      }
      const auto m = result("packing", "contacts");
      if (!m || static_cast<std::int64_t>(*m) != final_count.total) {
        return fmt::format("6: packing reports {} contacts, the recount {}", m ? *m : NAN,
                           final_count.total);
      }
    }
    if (has("coordination")) {
      // 5 and 6 on the coordination matrix.
      auto q = db_.prepare(
          "SELECT component_i, component_j, particles_i, contacts, coordination "
          "FROM coordination_matrix WHERE scene_id = ?");
      q.bind(1, scene_);
      struct Entry {
        double particles_i, contacts, coordination;
      };
      std::map<std::pair<int, int>, Entry> matrix;
      while (q.step()) {
        matrix[{static_cast<int>(q.column_int(0)), static_cast<int>(q.column_int(1))}] = {
            q.column_double(2), q.column_double(3), q.column_double(4)};
      }
      if (matrix.empty()) return "5: no coordination matrix";
      if (mutate == 5) {
        for (auto& [ij, e] : matrix) {
          if (ij.first != ij.second) {
            e.coordination *= 1.0 + 1e-9;
            break;
          }
        }
      }
      for (const auto& [ij, e] : matrix) {
        const auto [i, j] = ij;
        const auto mirror = matrix.find({j, i});
        if (mirror == matrix.end()) return fmt::format("5: Z_{}{} has no Z_{}{}", i, j, j, i);
        const double left = e.particles_i * e.coordination;
        const double right = mirror->second.particles_i * mirror->second.coordination;
        if (!same_ratio(left, right, 1e-12) && !(left == 0 && right == 0)) {
          return fmt::format("5: N_{0} Z_{0}{1} = {2} but N_{1} Z_{1}{0} = {3}", i, j, left, right);
        }
        const auto found = final_count.per_components.find({std::min(i, j), std::max(i, j)});
        const double expected = found == final_count.per_components.end() ? 0.0 : found->second;
        if (e.contacts != expected) {
          return fmt::format("6: M_{}{} = {} in the coordination matrix, {} in the recount", i, j,
                             e.contacts, expected);
        }
        if (static_cast<int>(e.particles_i) != per_component[i]) {
          return fmt::format("1: the coordination matrix has {} particles of component {}, the "
                             "sample {}", e.particles_i, i, per_component[i]);
        }
      }
    }
    return "";
  }

  SqliteConnection& db_;
  fs::path store_;
  std::int64_t scene_ = 0;
  std::map<std::string, std::string> keys_;
};

// What the LAMMPS stages of a scene measured: phi, steps and the largest
// relative overlap of compress (c) and adhere (a), and their CPU seconds.
std::string measured(SqliteConnection& db, std::int64_t scene_id) {
  std::string out;
  for (const char* stage : {"compress", "adhere"}) {
    auto q = db.prepare(
        "SELECT name, value FROM results WHERE scene_id = ? AND stage = ? AND name IN "
        "('phi', 'steps', 'max_relative_overlap', 'Z')");
    q.bind(1, scene_id).bind(2, std::string(stage));
    std::map<std::string, double> v;
    while (q.step()) v[q.column_text(0)] = q.column_double(1);
    auto cpu = db.prepare("SELECT cpu_seconds FROM stage_runs WHERE scene_id = ? AND stage = ?");
    cpu.bind(1, scene_id).bind(2, std::string(stage));
    const bool has_cpu = cpu.step() && !std::holds_alternative<std::nullptr_t>(cpu.column(0));
    if (v.empty() && !has_cpu) continue;
    if (!out.empty()) out += "; ";
    out += stage[0];
    if (!v.empty()) {
      out += fmt::format(" phi {:.4f} Z {:.2f} steps {:.0f} overlap {:.2e}", v["phi"], v["Z"],
                         v["steps"], v["max_relative_overlap"]);
    }
    if (has_cpu) {
      out += fmt::format(" cpu {:.0f} s", cpu.column_double(0));
    }
  }
  return out;
}

// The stage whose status decides a scene that did not finish, and its row.
struct StageState {
  std::string stage, status, error;
};

Row classify_scene(const Case& c, std::int64_t scene_id, const std::string& label,
                   const std::vector<StageState>& stages, SceneChecker& checker,
                   const nlohmann::json& params) {
  Row row{c.id, c.axis, c.value, c.campaign, scene_id, label, "", "", ""};
  const StageState* invalid = nullptr;
  const StageState* failed = nullptr;
  const StageState* unfinished = nullptr;
  for (const auto& s : stages) {
    if (s.status == "invalid" && !invalid) invalid = &s;
    if (s.status == "failed" && !failed) failed = &s;
    // The stage the limit stopped, rather than one still waiting for it.
    if (s.status == "interrupted" || (s.status == "pending" && !unfinished)) unfinished = &s;
  }
  if (failed) {
    row.klass = "defect";
    row.reason = fmt::format("{} failed: {}", failed->stage, failed->error);
  } else if (invalid) {
    row.klass = "caught";
    row.reason = fmt::format("{} invalid: {}", invalid->stage, invalid->error);
  } else if (unfinished || c.note == "timeout") {
    row.klass = "defect";
    row.reason = unfinished ? fmt::format("wall-time limit: {} {}", unfinished->stage,
                                          unfinished->status)
                            : "wall-time limit";
  } else if (stages.empty()) {
    row.klass = "defect";
    row.reason = "no stage ran";
  } else {
    const std::string broken = checker.check(scene_id, params);
    row.klass = broken.empty() ? "converged" : "defect";
    row.reason = broken.empty() ? "" : "invariant " + broken;
  }
  row.measured = measured(checker.db(), scene_id);
  // The error column keeps the log path; the table needs the reason only.
  const auto log = row.reason.find(" (log: ");
  if (log != std::string::npos) row.reason.erase(log);
  return row;
}

std::string csv_quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string md_cell(std::string s) {
  std::replace(s.begin(), s.end(), '|', '/');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 7 && std::string(argv[1]) == "--mutate") {
    mutate = std::atoi(argv[2]);
    argv += 2;
    argc -= 2;
  }
  if (argc != 5 || mutate < 0 || mutate > 6) {
    std::cerr << "usage: stress_check [--mutate K] STORE CASES_TSV TABLE_MD TABLE_CSV\n";
    return 2;
  }
  try {
    const fs::path store = argv[1];
    SqliteConnection db(store / "results.sqlite", true);
    SceneChecker checker(db, store);
    std::vector<Row> rows;
    for (const Case& c : read_cases(argv[2])) {
      if (c.note.rfind("refused: ", 0) == 0) {
        rows.push_back({c.id, c.axis, c.value, c.campaign, 0, "", "caught",
                        "refused at plan time: " + c.note.substr(9), ""});
        continue;
      }
      auto scenes = db.prepare(
          "SELECT s.scene_id, s.label, s.params_json FROM scenes s JOIN campaigns c "
          "USING (campaign_id) WHERE c.name = ? AND s.active = 1 ORDER BY s.scene_id");
      scenes.bind(1, c.campaign);
      bool any = false;
      while (scenes.step()) {
        any = true;
        const std::int64_t scene_id = scenes.column_int(0);
        std::vector<StageState> stages;
        auto runs = db.prepare(
            "SELECT stage, status, COALESCE(error, '') FROM stage_runs WHERE scene_id = ? "
            "ORDER BY started_at");
        runs.bind(1, scene_id);
        while (runs.step()) stages.push_back({runs.column_text(0), runs.column_text(1), runs.column_text(2)});
        rows.push_back(classify_scene(c, scene_id, scenes.column_text(1), stages, checker,
                                      nlohmann::json::parse(scenes.column_text(2))));
      }
      if (!any) {
        rows.push_back({c.id, c.axis, c.value, c.campaign, 0, "", "defect",
                        fmt::format("no scene recorded (ppipe run exited {}; {})", c.exit_code,
                                    c.note),
                        ""});
      }
    }

    std::ofstream csv(argv[4]);
    csv << "case,axis,value,campaign,scene_id,class,reason,measured\n";
    std::ofstream md(argv[3]);
    md << "| case | axis | value | scene | class | reason | measured |\n"
          "|---|---|---|---|---|---|---|\n";
    std::map<std::string, int> per_class;
    for (const Row& r : rows) {
      ++per_class[r.klass];
      csv << fmt::format("{},{},{},{},{},{},{},{}\n", csv_quote(r.case_id), csv_quote(r.axis),
                         csv_quote(r.value), csv_quote(r.campaign), r.scene_id, r.klass,
                         csv_quote(r.reason), csv_quote(r.measured));
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", md_cell(r.case_id),
                        md_cell(r.axis), md_cell(r.value),
                        r.scene_id ? std::to_string(r.scene_id) : "-", r.klass, md_cell(r.reason),
                        md_cell(r.measured));
    }
    md << "\n";
    for (const auto& [klass, count] : per_class) md << fmt::format("{}: {}  \n", klass, count);
    md << fmt::format("largest tilt over its edge of a final cell: {:.3f} (scene {})\n",
                      checker.largest_tilt, checker.largest_tilt_scene);
    md.close();
    std::cout << std::ifstream(argv[3]).rdbuf();
    return per_class.count("defect") ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "stress_check: " << e.what() << "\n";
    return 2;
  }
}
