#include "sim/sim_writer.h"

#include <algorithm>
#include <cstdio>

#include "io/h5.h"
#include "io/version.h"

namespace braid {

SimWriter::SimWriter(const std::string& path, const RodModel& model)
    : h5_(std::make_unique<H5Writer>(path, "simulation")) {
  const size_t ne = model.elements.size(), nn = model.node_wire.size();
  std::vector<int64_t> el, ew, nw(model.node_wire.begin(), model.node_wire.end());
  std::vector<double> l0;
  for (const Element& e : model.elements) {
    el.push_back(e.nodes[0]);
    el.push_back(e.nodes[1]);
    ew.push_back(e.wire);
    l0.push_back(e.rest_length);
  }
  h5_->write("/topology/elements", el, {ne, 2});
  h5_->write("/topology/element_wire", ew, {ne});
  h5_->write("/topology/node_wire", nw, {nn});
  h5_->write("/topology/rest_length", l0, {ne});
}

SimWriter::~SimWriter() = default;

void SimWriter::frame(const RodState& s, const ElementEnergies& e, int64_t step, Real deployment,
                      const std::string& label) {
  char name[32];
  std::snprintf(name, sizeof name, "/frames/%06d", frames_);
  const std::string g(name);
  const size_t n = s.x.size();
  std::vector<double> x(3 * n), R(9 * n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) x[3 * i + k] = s.x[i](k);
    const Mat3 M = s.q[i].toRotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R[9 * i + 3 * r + c] = M(r, c);
  }
  h5_->write(g + "/position", x, {n, 3});
  h5_->write(g + "/triad", R, {n, 3, 3});
  h5_->write(g + "/energy_stretch", e.stretch);
  h5_->write(g + "/energy_bend", e.bend);
  h5_->write(g + "/energy_twist", e.twist);
  h5_->attr(g, "time", s.time);
  h5_->attr(g, "deployment", deployment);
  h5_->attr(g, "step", step);
  h5_->attr(g, "label", label);
  h5_->flush();
  ++frames_;
}

void SimWriter::history(const HistoryRow& row) { rows_.push_back(row); }

Real SimWriter::max_kinetic_strain_ratio() const {
  Real r = 0;
  for (const HistoryRow& h : rows_)
    if (h.energy.strain() > 0) r = std::max(r, h.energy.kinetic / h.energy.strain());
  return r;
}

void SimWriter::finish(const std::map<std::string, double>& numbers,
                       const std::map<std::string, std::string>& strings) {
  auto column = [&](const char* name, auto get) {
    std::vector<double> v;
    for (const HistoryRow& h : rows_) v.push_back(get(h));
    h5_->write(std::string("/history/") + name, v);
  };
  column("time", [](const HistoryRow& h) { return h.time; });
  column("deployment", [](const HistoryRow& h) { return h.deployment; });
  column("phase", [](const HistoryRow& h) { return double(h.phase); });
  column("dt", [](const HistoryRow& h) { return h.dt; });
  column("stretch", [](const HistoryRow& h) { return h.energy.stretch; });
  column("bend", [](const HistoryRow& h) { return h.energy.bend; });
  column("twist", [](const HistoryRow& h) { return h.energy.twist; });
  column("kinetic", [](const HistoryRow& h) { return h.energy.kinetic; });
  column("contact", [](const HistoryRow& h) { return h.energy.contact; });
  column("friction_dissipated", [](const HistoryRow& h) { return h.energy.friction_dissipated; });
  column("contact_damping_dissipated", [](const HistoryRow& h) { return h.energy.contact_damping_dissipated; });
  column("damping_dissipated", [](const HistoryRow& h) { return h.energy.damping_dissipated; });
  column("external_work", [](const HistoryRow& h) { return h.energy.external_work; });
  column("steps", [](const HistoryRow& h) { return double(h.steps); });
  if (catheter_column_) column("catheter_force", [](const HistoryRow& h) { return h.catheter_force; });
  if (pusher_column_) column("pusher_force", [](const HistoryRow& h) { return h.pusher_force; });
  for (const auto& [k, v] : numbers) h5_->attr("/", k, v);
  for (const auto& [k, v] : strings) h5_->attr("/", k, v);
  h5_->attr("/", "steps", static_cast<int64_t>(rows_.empty() ? 0 : rows_.back().steps));
  h5_->attr("/", "max_kinetic_strain_ratio", max_kinetic_strain_ratio());
  h5_->attr("/", "version", BRAID_VERSION);
  h5_->attr("/", "commit", BRAID_GIT_COMMIT);
  h5_->finish();
}

}  // namespace braid
