// SPDX-License-Identifier: MIT
// rime.io: one HDF5 file per run (case attributes, observer time series, field snapshots) with an
// XDMF sidecar for ParaView and a CSV of the observers. HDF5 stays behind the interface.
module;
#include <memory>
#include <string>
#include <vector>
export module rime.io;
export import rime.stepper;
import rime.scene;

export namespace rime {

// Writes <dir>/<stem>.h5, <stem>.xmf and <stem>.csv. Files are written under a temporary name and
// renamed on close; the destructor closes too, so an exception mid-run keeps what was written.
// What a writer has recorded, saved with a checkpoint so a resumed run's writer continues the same files.
struct WriterState {
  std::vector<std::vector<double>> rows;  // observer rows, observer_columns() order
  std::vector<double> frame_t;            // field snapshots written: time and particle count
  std::vector<double> frame_n;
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

// The observer columns, in file order, with their units.
struct Column { const char* name; const char* unit; };
std::vector<Column> observer_columns();

}  // namespace rime
