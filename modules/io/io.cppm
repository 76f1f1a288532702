// SPDX-License-Identifier: MIT
// rime.io: one HDF5 file per run (case attributes, observer time series, field snapshots) with an
// XDMF sidecar for ParaView and a CSV of the observers; and the TOML case-file reader. HDF5 and toml++
// stay behind the interface.
module;
#include <memory>
#include <string>
#include <string_view>
#include <vector>
export module rime.io;
export import rime.stepper;
import rime.scene;
import rime.cases;

export namespace rime {

// Writes <dir>/<stem>.h5, <stem>.xmf and <stem>.csv. Files are written under a temporary name and
// renamed on close; the destructor closes too, so an exception mid-run keeps what was written.
// What a writer has recorded, saved with a checkpoint so a resumed run's writer continues the same files.
struct WriterState {
  std::vector<std::vector<double>> rows;  // observer rows, observer_columns() order
  std::vector<double> frame_t;            // field snapshots written: time and particle count
  std::vector<double> frame_n;
};

// One parameter of the resolved case, and where its value came from (preset, file or flag).
struct ResolvedParameter {
  std::string name, value, source;
};

template <int D> class RunWriter {
public:
  RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c);
  // Reopens the files of an interrupted run (<stem>.h5.part, or <stem>.h5 if it was closed) and drops
  // what was written after `resume` was saved. A file HDF5 cannot open is kept as <stem>.h5.corrupt and
  // a new one started; notice() then says so.
  RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c, const WriterState& resume);
  WriterState state() const;
  void flush();                                 // to disk, so a killed run leaves a readable file
  const std::string& notice() const;
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  void write_observers(const Snapshot<D>& s);  // one row of the time series
  void write_fields(const Snapshot<D>& s);     // one particle snapshot (also writes its observer row)
  // The resolved case: /parameters/value and /parameters/source, one string attribute a parameter
  // (kept as they are in a file that already has them: a resumed run's)
  void write_parameters(const std::vector<ResolvedParameter>& parameters);
  void close();
  std::string h5_path() const;
  std::string xdmf_path() const;
  std::string csv_path() const;
  std::size_t field_snapshots() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A checkpoint file: the run's state, and what an application needs to resume it (its command line,
// its own loop variables, its writer's state). Written to <path>.part and renamed, so the last good
// checkpoint is never half-written.
struct CheckpointExtras {
  std::vector<std::string> command;
  std::vector<double> values;
  WriterState writer;
};
template <int D> void save_checkpoint(const std::string& path, const Checkpoint<D>& c, const CheckpointExtras& extras = {});
template <int D> Checkpoint<D> load_checkpoint(const std::string& path, CheckpointExtras* extras = nullptr);
// The command line saved in a checkpoint (to rebuild its case before loading it).
std::vector<std::string> checkpoint_command(const std::string& path);

// A case file (TOML: [droplet], [wall], [surface], [ice], [numerics]; see cases/*.toml) applied over `d`:
// the keys it names replace d's values. Throws InputError naming the file, line, key, value and range.
// `named`, where given, receives the parameters the file names (case_parameters' names: surface.weber
// names surface.sigma, droplet.reynolds droplet.viscosity).
void apply_case_file(const std::string& path, DropletImpact& d, std::vector<std::string>* named = nullptr);
// The same for a case file's text; `path` names it in errors.
void apply_case_text(std::string_view content, const std::string& path, DropletImpact& d, std::vector<std::string>* named = nullptr);
// A WallViscosity by its case-file name, approaching_only or symmetric (the caller has checked the name).
WallViscosity wall_viscosity_named(const std::string& name);

// The observer columns, in file order, with their units.
struct Column { const char* name; const char* unit; };
std::vector<Column> observer_columns();

}  // namespace rime
