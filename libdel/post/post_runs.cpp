#include "libdel/post/post_runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libdel/core/error.hpp"
#include "libdel/post/history_file.hpp"
#include "libdel/io/h5.hpp"

namespace del::post {

double run_modal_ke(const ModalKeOptions& o, const io::Provenance& prov, const Log& log) {
  const io::InputFile hist(o.history, io::schema::history);
  const io::InputFile modes(o.modes, io::schema::modes);
  // Both must come from the same wing: the DOF numbering is that wing's plate mesh.
  const std::string hw = hist.input_uuid("wing"), mw = modes.input_uuid("wing");
  DEL_REQUIRE(!hw.empty() && hw == mw, o.history << " was made from wing " << (hw.empty() ? "(none recorded)" : hw)
                                                 << " but " << o.modes << " from wing "
                                                 << (mw.empty() ? "(none recorded)" : mw)
                                                 << ": use modes of the wing the run used");
  const ModalBasis basis = read_modal_basis(modes, o.count);
  const auto k = static_cast<std::size_t>(basis.shapes.cols());
  const auto n_dof = static_cast<std::size_t>(basis.shapes.rows());
  DEL_REQUIRE(hist.root().has("state"), o.history << ": no structural state (/state) to project: "
                                                  << "the run must sample the state (delrun --state-every)");
  const auto state = hist.root().open_group("state");
  const h5::Dims dv = state.dims("velocity"), dt = state.dims("time");
  DEL_REQUIRE(dv.size() == 2 && dv[1] == n_dof, o.history << ": /state/velocity has " << (dv.size() == 2 ? dv[1] : 0)
                                                          << " freedoms, " << o.modes << " has " << n_dof);
  DEL_REQUIRE(dt.size() == 2 && dt[0] == dv[0], o.history << ": /state/time and /state/velocity differ in length");
  const std::size_t n = dv[0];
  DEL_REQUIRE(n > 0, o.history << ": /state holds no samples yet");

  io::OutputFile out(o.output, io::schema::modal_ke, prov);
  out.add_input("history", hist);
  out.add_input("modes", modes);
  // The wing lineage passes through, so classify can check a modal-ke against its history.
  out.root().set_attr("input.wing.uuid", hw);
  out.root().write_strings("labels", basis.labels);
  out.root().write("frequency_hz", basis.frequency_hz);
  h5::Appendable a_time(out.root(), "time", 1), a_vel(out.root(), "modal_velocity", k),
      a_ke(out.root(), "kinetic_energy", k), a_frac(out.root(), "fraction", k),
      a_total(out.root(), "total_kinetic_energy", 1), a_unc(out.root(), "uncaptured_fraction", 1);

  // Stream the state in blocks of about 1 M values (8 MB): memory is set by the block, not by
  // the length of the run.
  const std::size_t block = std::max<std::size_t>(16, (std::size_t{1} << 20) / n_dof);
  double worst = 0;
  Progress progress(log, "state samples", static_cast<long>(n));
  for (std::size_t r0 = 0; r0 < n; r0 += block) {
    const auto tv = state.read_rows("time", r0, block);
    const auto vv = state.read_rows("velocity", r0, block);
    const std::size_t m = tv.size();
    for (std::size_t i = 0; i < vv.size(); ++i)
      DEL_REQUIRE(std::isfinite(vv[i]), o.history << ": /state/velocity sample " << r0 + i / n_dof << " freedom "
                                                  << i % n_dof << " is not finite");
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> v(
        vv.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n_dof));
    const ModalEnergySeries s = modal_energies(basis, v);
    using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMat vel = s.modal_velocity, ke = s.energy, frac = s.energy;
    for (std::size_t i = 0; i < m; ++i)
      if (s.total[static_cast<Eigen::Index>(i)] > 0)
        frac.row(static_cast<Eigen::Index>(i)) /= s.total[static_cast<Eigen::Index>(i)];
    a_time.append(tv);
    a_vel.append(std::span<const double>(vel.data(), m * k));
    a_ke.append(std::span<const double>(ke.data(), m * k));
    a_frac.append(std::span<const double>(frac.data(), m * k));
    a_total.append(std::span<const double>(s.total.data(), m));
    a_unc.append(std::span<const double>(s.uncaptured.data(), m));
    worst = std::max(worst, s.uncaptured.maxCoeff());
    progress.update(static_cast<long>(r0 + m));
  }
  progress.finish();
  out.commit();

  log.note(std::to_string(n) + " samples, " + std::to_string(k) +
           " modes; largest share of kinetic energy outside them: " + std::to_string(worst));
  return worst;
}

Verdict run_classify(const ClassifyRunOptions& o, const io::Provenance& prov, const Log& log) {
  const io::InputFile hist(o.history, io::schema::history);
  const History h = read_history_series(hist);
  std::optional<ModalEnergies> modal;
  if (!o.modal_ke.empty()) {
    const io::InputFile mk(o.modal_ke, io::schema::modal_ke);
    mk.require_made_from("history", hist);
    modal = read_modal_energies(mk);
  }
  const auto t = h.column("time"), plunge = h.column("tip_plunge"), pitch = h.column("tip_pitch");
  for (const auto* col : {&t, &plunge, &pitch})
    for (std::size_t i = 0; i < col->size(); ++i)
      DEL_REQUIRE(std::isfinite((*col)[i]), o.history << ": /series row " << i << " has a non-finite "
                                                      << (col == &t        ? "time"
                                                          : col == &plunge ? "tip_plunge"
                                                                           : "tip_pitch"));
  ClassifyOptions co = o.classify;
  // The natural frequencies and the chord are known from the run: for the frequency ratios and
  // the pitch's participation. The cycle itself is measured from the response.
  if (co.natural_bending_hz <= 0) co.natural_bending_hz = h.first_bending_hz;
  if (co.reference_length <= 0) co.reference_length = h.root_chord;
  if (modal && co.torsion_hz <= 0)
    for (std::size_t j = 0; j < modal->labels.size() && j < modal->frequency_hz.size(); ++j)
      if (modal->labels[j] == "1T") co.torsion_hz = modal->frequency_hz[j];
  const double span = t.empty() ? 0.0 : t.back() - t.front();
  const double cycle = co.period > 0 ? co.period : mean_period(t, plunge);
  DEL_REQUIRE(cycle > 0 && span >= cycle, o.history
                                              << ": covers " << span << " s, shorter than one cycle"
                                              << (cycle > 0 ? " (" + std::to_string(cycle) + " s)" : std::string()));
  const Verdict v = classify(t, plunge, pitch, modal ? &*modal : nullptr, co);

  nlohmann::json j = to_json(v, co);
  j["schema"] = io::schema::stamp(io::schema::verdict);
  j["history"] = {{"path", o.history}, {"uuid", hist.uuid()}};
  if (!o.modal_ke.empty()) j["modal_ke"] = o.modal_ke;
  j["producer"] = prov.program;
  j["command_line"] = prov.command_line;
  j["created"] = io::utc_now();
  io::write_text_atomically(o.output, j.dump(2) + "\n");
  // The summary names what decided: a mode's modal velocity, or the tip plunge.
  const SignalGrowth* g = &v.plunge;
  for (const auto& m : v.modes)
    if (m.label == v.governing) g = &m.growth;
  const std::string what = v.governing.empty() ? std::string("plunge") : "mode " + v.governing;
  char line[320];
  std::snprintf(line, sizeof line,
                "%s: %s [%s] (confidence %.2f), %.3f Hz [%.3f, %.3f], %s growth %+.4f per cycle [%+.4f, %+.4f]",
                o.history.c_str(), v.cls.c_str(), v.category.label.c_str(), v.confidence, v.frequency, v.frequency_lo,
                v.frequency_hi, what.c_str(), g->per_cycle, g->per_cycle_lo, g->per_cycle_hi);
  log.result(line);
  return v;
}

}  // namespace del::post
