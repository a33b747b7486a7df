// Output at intervals of simulated time (fix crush/output): when the next output is due, whatever
// the timestep does, and the ParaView collection (.pvd) that lists the written files with their times.
#ifndef CRUSH_MODEL_OUTPUT_SCHEDULE_H
#define CRUSH_MODEL_OUTPUT_SCHEDULE_H

#include <string>
#include <vector>

namespace crush {

// Outputs at t = k·interval (k integer) on a clock: the first step at or after each of them writes.
class OutputSchedule {
 public:
  explicit OutputSchedule(double interval);  // interval > 0 (s)

  double interval() const { return interval_; }
  // The first output time at or after t (a clock reading within 1e-9·interval below a multiple
  // counts as on it).
  double first_at_or_after(double t) const;
  // Is an output due at clock reading t? (true once per multiple of the interval)
  bool due(double t) const { return t >= next_ - tolerance(); }
  // An output was written at t: the next one is the first multiple after t.
  void written(double t);
  // Restart the schedule at t (the first output is the first multiple at or after t).
  void start(double t) { next_ = first_at_or_after(t); }
  double next() const { return next_; }

 private:
  double tolerance() const { return 1e-9 * interval_; }
  double interval_;
  double next_ = 0.0;
};

// One file of a time series in a ParaView collection.
struct CollectionEntry {
  double time = 0.0;  // s
  std::string file;   // relative to the .pvd file's folder
};

// The text of a .pvd file: <VTKFile type="Collection"> with one DataSet per entry, times with 17
// significant digits.
std::string pvd_collection(const std::vector<CollectionEntry> &entries);

// The entries of a .pvd text written by pvd_collection (its DataSet lines; anything else is skipped).
std::vector<CollectionEntry> read_pvd_collection(const std::string &text);

// A row of whitespace-separated fields with every non-integer number written with `digits`
// significant digits (%.Ng; 1 <= digits <= 17): LIGGGHTS writes $(...) with 20 digits, most of
// them noise. Integers (step counts, body counts: no '.', 'e', 'E', "inf", "nan") and words stay
// as they are; fields are separated by one space.
std::string rounded_row(const std::string &row, int digits);

// `pattern` with its '*' replaced by the step (the file name of a LIGGGHTS dump with one file per
// step, no padding); unchanged without '*'.
std::string dump_file_name(const std::string &pattern, long long step);

}  // namespace crush

#endif
