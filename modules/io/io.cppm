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
template <int D> class RunWriter {
public:
  RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c);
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

// The observer columns, in file order, with their units.
struct Column { const char* name; const char* unit; };
std::vector<Column> observer_columns();

}  // namespace rime
