#include "sim/checkpoint.h"

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/errors.h"
#include "io/h5.h"
#include "io/version.h"

namespace braid {

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int sig) { g_stop = sig; }

}  // namespace

void catch_stop_signals() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

RunControl::RunControl(const RunOptions& opt, double checkpoint_every_wall_s)
    : opt_(opt), checkpoint_(opt.checkpoint.empty() ? opt.output + ".ckpt" : opt.checkpoint),
      every_(checkpoint_every_wall_s), start_(std::chrono::steady_clock::now()), builds_(this_build()) {}

std::string this_build() { return BRAID_GIT_COMMIT; }

void RunControl::continue_builds(const H5Reader& r) {
  const std::string before = r.has_attr("/", "builds") ? r.attr_string("/", "builds") : "unrecorded";
  const size_t comma = before.rfind(',');
  const std::string last = comma == std::string::npos ? before : before.substr(comma + 1);
  if (last == this_build()) {
    builds_ = before;
    return;
  }
  builds_ = before + "," + this_build();
  std::cerr << "braid-sim: warning: " << r.path() << " was written by the build of commit " << last
            << "; this build (commit " << this_build() << ") continues the run (the output's attribute "
            << "'builds' names both)\n";
}

double RunControl::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double RunControl::wall() const { return wall_before + elapsed(); }

void RunControl::require_checkpoint() const {
  if (!std::ifstream(checkpoint_)) throw InputError(checkpoint_ + ": no checkpoint to restart from");
}

bool RunControl::resume_from_checkpoint(const RunInputs& inputs) const {
  if (opt_.restart) return true;
  if (!opt_.resume || !std::ifstream(checkpoint_)) return false;
  std::vector<std::string> changed;
  {
    H5Reader r(checkpoint_);  // closed before the rename
    r.expect_kind("checkpoint");
    if (!r.has_attr("/", "inputs")) return true;
    changed = inputs.changed_since(r.attr_string("/", "inputs"));
  }
  if (changed.empty()) return true;
  const std::string stale = checkpoint_ + ".stale";
  std::remove(stale.c_str());
  if (std::rename(checkpoint_.c_str(), stale.c_str()) != 0)
    throw RuntimeError(checkpoint_ + ": cannot move the checkpoint of other inputs to " + stale);
  std::cerr << "braid-sim: warning: " << checkpoint_ << " was written for other inputs (changed since: "
            << inputs.describe(changed) << "); moved to " << stale << ", running from the start\n";
  return false;
}

std::string RunControl::stop_reason(long steps) const {
  if (opt_.stop_after_steps > 0 && steps >= opt_.stop_after_steps) return "--stop-after-steps";
  if (g_stop) return "signal " + std::to_string(int(g_stop));
  return "";
}

bool RunControl::checkpoint_due() const { return elapsed() - last_ >= every_; }

void RunControl::checkpointed() { last_ = elapsed(); }

void RunControl::report_stop(const std::string& reason, Real time) const {
  std::cerr << "braid-sim: interrupted by " << reason << " at t = " << time << " s; checkpoint written to "
            << checkpoint_ << " (continue with --restart)\n";
}

void RunInputs::add_text(const std::string& label, const std::string& text, const std::string& where) {
  items_.push_back({label, sha256(text), where});
}

void RunInputs::add_file(const std::string& label, const std::string& path) {
  items_.push_back({label, file_sha256(path), path});
}

std::string RunInputs::fingerprint() const {
  std::string out;
  for (const Item& it : items_) out += it.label + "=" + it.hash + ";";
  return out;
}

std::vector<std::string> RunInputs::changed_since(const std::string& fingerprint) const {
  const std::string all = ";" + fingerprint;  // every item then reads ";label=hash;"
  std::vector<std::string> changed;
  for (const Item& it : items_)
    if (all.find(";" + it.label + "=" + it.hash + ";") == std::string::npos) changed.push_back(it.label);
  return changed;
}

std::string RunInputs::describe(const std::vector<std::string>& labels) const {
  std::string out;
  for (const std::string& label : labels) {
    out += (out.empty() ? "" : ", ") + label;
    for (const Item& it : items_)
      if (it.label == label && !it.where.empty()) out += " (" + it.where + ")";
  }
  return out;
}

void write_checkpoint_inputs(H5Writer& w, const RunInputs& inputs) {
  w.attr("/", "inputs", inputs.fingerprint());
}

void write_checkpoint_builds(H5Writer& w, const RunControl& control) { w.attr("/", "builds", control.builds()); }

void expect_checkpoint_inputs(const H5Reader& r, const RunInputs& inputs) {
  if (!r.has_attr("/", "inputs")) return;
  const std::vector<std::string> changed = inputs.changed_since(r.attr_string("/", "inputs"));
  if (changed.empty()) return;
  throw InputError(r.path() + ": checkpoint written for other inputs; changed since: " + inputs.describe(changed) +
                   ".  Delete the checkpoint to run from the start, or restore the inputs that wrote it");
}

void write_checkpoint_scene(H5Writer& w, const std::string& scene_kind) { w.attr("/", "scene_kind", scene_kind); }

void expect_checkpoint_scene(const H5Reader& r, const std::string& scene_kind, bool legacy_ok) {
  if (!r.has_attr("/", "scene_kind")) {
    if (legacy_ok) return;
    throw InputError(r.path() + ": checkpoint does not name its scene (written by another kind of run)");
  }
  const std::string k = r.attr_string("/", "scene_kind");
  if (k != scene_kind)
    throw InputError(r.path() + ": checkpoint of a 'scene: " + k + "' run, not of 'scene: " + scene_kind + "'");
}

}  // namespace braid
