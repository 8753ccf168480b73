#include "stages/lammps/run_artifact.h"

#include "stages/lammps/contact_classes.h"

#include <stdexcept>

namespace ppipe::lammps {

namespace {

std::vector<double> flatten(const std::vector<geometry::Vec3>& rows) {
  std::vector<double> flat;
  flat.reserve(3 * rows.size());
  for (const auto& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  return flat;
}

void write_pairs(store::Hdf5Writer& out, const std::string& group,
                 const std::vector<geometry::Contact>& list, const std::vector<double>& forces,
                 bool as_gap) {
  const std::uint64_t m = list.size();
  std::vector<std::int32_t> pairs, images;
  std::vector<double> amount;
  for (const auto& c : list) {
    pairs.push_back(static_cast<std::int32_t>(c.i));
    pairs.push_back(static_cast<std::int32_t>(c.j));
    images.insert(images.end(), c.image.begin(), c.image.end());
    amount.push_back(as_gap ? -c.overlap : c.overlap);
  }
  out.write(group + "/pairs", pairs, {m, 2});
  out.write(group + "/image", images, {m, 3});
  out.write(group + (as_gap ? "/gap" : "/overlap"), amount, {m});
  out.write(group + "/normal_force", forces, {m});
}

std::vector<std::int32_t> counts_of(const std::vector<geometry::Contact>& list, std::size_t n) {
  std::vector<std::int32_t> counts(n, 0);
  for (const auto& c : list) {
    ++counts[c.i];
    ++counts[c.j];
  }
  return counts;
}

template <typename T>
std::vector<std::array<T, 3>> rows_of(const std::vector<T>& flat, std::size_t n,
                                      const std::string& what) {
  if (flat.size() != 3 * n) throw std::runtime_error("run.h5: " + what + " is not (N, 3)");
  std::vector<std::array<T, 3>> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return rows;
}

}  // namespace

void write_run_file(const std::filesystem::path& file, const store::ArtifactIdentity& identity,
                    const std::string& phase, const geometry::PeriodicCell& cell,
                    const GatheredAtoms& atoms, const PackingAnalysis& analysis,
                    const std::vector<TimeSeriesRow>& rows) {
  const std::uint64_t n = atoms.size();
  store::Hdf5Writer out(file, identity);
  out.write_attribute("phase", phase);
  out.write_attribute("steps", rows.empty() ? 0.0 : static_cast<double>(rows.back().step));

  std::vector<geometry::Vec3> unwrapped(n);
  std::vector<std::int32_t> images;
  images.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& m = atoms.images[i];
    unwrapped[i] = geometry::add(atoms.positions[i], cell.image_shift({m[0], m[1], m[2]}));
    images.insert(images.end(), m.begin(), m.end());
  }
  out.write("particles/positions", flatten(atoms.positions), {n, 3});
  out.write("particles/image", images, {n, 3});
  out.write("particles/unwrapped_positions", flatten(unwrapped), {n, 3});
  out.write("particles/velocities", flatten(atoms.velocities), {n, 3});
  out.write("particles/diameters", atoms.diameters, {n});
  std::vector<std::int32_t> counts(analysis.contact_counts.begin(), analysis.contact_counts.end());
  out.write("particles/contact_count", counts, {n});
  out.write("particles/bonded_count", counts_of(analysis.lists.near_pairs, n), {n});

  const auto& s = cell.shape();
  out.write("box/H", std::vector<double>{s.lx, s.xy, s.xz, 0.0, s.ly, s.yz, 0.0, 0.0, s.lz},
            {3, 3});
  out.write("box/origin", std::vector<double>{cell.lo()[0], cell.lo()[1], cell.lo()[2]}, {3});
  write_pairs(out, "contacts", analysis.lists.contacts, analysis.contact_force, false);
  write_pairs(out, "bonded", analysis.lists.near_pairs, analysis.bonded_force, true);

  const auto& columns = time_series_columns();
  const std::uint64_t t = rows.size();
  std::vector<std::vector<double>> series(columns.size());
  std::vector<double> boxes;
  for (const auto& row : rows) {
    const auto values = time_series_values(row);
    for (std::size_t c = 0; c < columns.size(); ++c) series[c].push_back(values[c]);
    boxes.insert(boxes.end(), row.box_h.begin(), row.box_h.end());
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    out.write("timeseries/" + columns[c], series[c], {t});
  }
  out.write("timeseries/box_H", boxes, {t, 3, 3});
  const std::uint64_t per_row = rows.empty() ? 0 : rows.front().contact_numbers.size();
  std::vector<std::int32_t> contact_numbers;
  contact_numbers.reserve(t * per_row);
  for (const auto& row : rows) {
    if (row.contact_numbers.size() != per_row || per_row % kContactNumberBins != 0) {
      throw std::runtime_error("run.h5: the rows' contact-number counts differ in size");
    }
    contact_numbers.insert(contact_numbers.end(), row.contact_numbers.begin(),
                           row.contact_numbers.end());
  }
  out.write("timeseries/contact_numbers", contact_numbers,
            {t, per_row / kContactNumberBins, static_cast<std::uint64_t>(kContactNumberBins)});
  out.close();
}

RunFinalState read_run_final_state(const std::filesystem::path& file) {
  try {
    store::Hdf5Reader in(file);
    RunFinalState s;
    s.diameters = in.read_doubles("particles/diameters");
    const std::size_t n = s.diameters.size();
    s.positions = rows_of(in.read_doubles("particles/positions"), n, "particles/positions");
    s.images = rows_of(in.read_ints("particles/image"), n, "particles/image");
    s.velocities = rows_of(in.read_doubles("particles/velocities"), n, "particles/velocities");
    const auto counts = in.read_ints("particles/contact_count");
    if (counts.size() != n) throw std::runtime_error("run.h5: particles/contact_count is not (N)");
    s.contact_counts.assign(counts.begin(), counts.end());
    const auto h = in.read_doubles("box/H");
    const auto origin = in.read_doubles("box/origin");
    if (h.size() != 9 || origin.size() != 3) throw std::runtime_error("run.h5: bad box");
    std::copy(h.begin(), h.end(), s.box_h.begin());
    std::copy(origin.begin(), origin.end(), s.box_origin.begin());
    return s;
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace ppipe::lammps
