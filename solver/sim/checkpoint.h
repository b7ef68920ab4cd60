// Interruption and checkpoint bookkeeping shared by the long scenes (deployment, bench
// tests).  What a checkpoint holds is the scene's business; this is when it is written
// and what the run says about it:
//   - SIGINT/SIGTERM, once catch_stop_signals() ran, only set a flag: the run writes a
//     checkpoint after its current step and exits 1 (kExitRuntime) naming the file;
//   - --stop-after-steps N does the same once N steps are done (fault injection, tests);
//   - every `checkpoint_every_wall_s` of wall time a checkpoint is written and the run goes on;
//   - the wall time of a run restarted from a checkpoint includes the runs before it.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"

namespace braid {

class H5Reader;
class H5Writer;
class RunInputs;

/// How braid-sim runs a checkpointing scene (from the command line).
struct RunOptions {
  std::string output;           ///< result file
  std::string checkpoint;       ///< checkpoint file ("" = output + ".ckpt")
  bool restart = false;         ///< continue from the checkpoint
  /// Continue from the checkpoint if there is one written for this run's inputs; one
  /// written for other inputs is moved aside (RunControl::resume_from_checkpoint).
  bool resume = false;
  bool quiet = false;
  /// Fault injection (tests): behave as if interrupted once this many steps are done.
  long stop_after_steps = 0;
  /// Deployment only: run the crimp phase and write the crimped state to `output` (a
  /// file of kind "crimp") instead of a simulation file.
  bool crimp_only = false;
  /// Deployment only: start from this crimp file (written by crimp_only for the same
  /// scene, stent and catheter) instead of crimping again.
  std::string from_crimp;
};

/// From now on SIGINT and SIGTERM set a flag that RunControl::stop_reason() reports.
void catch_stop_signals();

class RunControl {
 public:
  /// Starts the wall clock of this process's part of the run.
  RunControl(const RunOptions& opt, double checkpoint_every_wall_s);

  const std::string& checkpoint() const { return checkpoint_; }
  /// InputError unless there is a checkpoint to restart from.
  void require_checkpoint() const;
  /// Whether the run continues from its checkpoint: with --restart always (the checks
  /// of the restart follow), with --resume if the checkpoint exists and was written for
  /// `inputs` (a checkpoint without that record counts as theirs, as on --restart).  A
  /// checkpoint of other inputs is renamed to <checkpoint>.stale (replacing an older one),
  /// with a warning naming what changed, and the run starts from the beginning; an
  /// unreadable one is an error, not stale.
  bool resume_from_checkpoint(const RunInputs& inputs) const;
  /// After a step: why the run must stop now ("--stop-after-steps", "signal 15"), or "".
  std::string stop_reason(long steps) const;
  /// The periodic checkpoint is due.
  bool checkpoint_due() const;
  /// A checkpoint was just written (restarts the periodic interval).
  void checkpointed();
  /// The message of an interrupted run, after its checkpoint was written.
  void report_stop(const std::string& reason, Real time) const;

  /// Wall time of the whole run [s]: this process plus `wall_before`.
  double wall() const;
  /// Wall time of the runs before a restart (kept in the checkpoint) [s].
  double wall_before = 0;

  /// The builds (git commits of braid-sim) that computed the run so far, oldest first,
  /// comma-separated: this build's alone, until a checkpoint or crimp file is continued.
  /// Written to every checkpoint, crimp file and output (root attribute `builds`).
  const std::string& builds() const { return builds_; }
  /// Continue the build record of the checkpoint or crimp file `r` ("unrecorded" for one
  /// written before the record existed); when this build is not the last one named there,
  /// it is appended, with a warning on stderr naming the file and both commits.
  void continue_builds(const H5Reader& r);

 private:
  double elapsed() const;
  const RunOptions& opt_;
  std::string checkpoint_;
  double every_, last_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::string builds_;
};

/// This build's entry in the record (the commit configured into it).
std::string this_build();

/// What a run reads, by content: the scene text and its input files, each as the
/// SHA-256 of its bytes (the hash the outputs' provenance already uses).  Every checkpoint records it, and a restart refuses a
/// checkpoint written for other inputs (an edited scene, a regenerated stent, artery or
/// SDF), naming the input that changed: continuing would silently mix two runs.
class RunInputs {
 public:
  /// `where`: what the text is made from, for the messages (e.g. "from artery.h5").
  void add_text(const std::string& label, const std::string& text, const std::string& where = "");
  /// InputError naming the file if it cannot be read (file_sha256).
  void add_file(const std::string& label, const std::string& path);
  /// "label=hash;label=hash;..." in the order added.
  std::string fingerprint() const;
  /// The labelled inputs whose hash differs from (or is missing in) `fingerprint`.
  std::vector<std::string> changed_since(const std::string& fingerprint) const;
  /// "label (where), label, ..." for these labels: a file input's `where` is its path.
  std::string describe(const std::vector<std::string>& labels) const;

 private:
  struct Item {
    std::string label, hash, where;
  };
  std::vector<Item> items_;
};

void write_checkpoint_inputs(H5Writer& w, const RunInputs& inputs);
/// The run's build record (RunControl::builds) as the root attribute `builds`.
void write_checkpoint_builds(H5Writer& w, const RunControl& control);
/// InputError (naming the checkpoint, what changed, and what to do) if the checkpoint
/// was written for other inputs.  A checkpoint without the record (written before it
/// existed) is accepted.
void expect_checkpoint_inputs(const H5Reader& r, const RunInputs& inputs);

/// Mark a checkpoint with the scene kind that wrote it.
void write_checkpoint_scene(H5Writer& w, const std::string& scene_kind);
/// InputError (naming the file) if the checkpoint was written by another kind of scene;
/// one without the mark is accepted only if `legacy_ok` (deployment checkpoints written
/// before the mark existed).
void expect_checkpoint_scene(const H5Reader& r, const std::string& scene_kind, bool legacy_ok = false);

}  // namespace braid
