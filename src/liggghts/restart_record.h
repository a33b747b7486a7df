// A fix's global restart record as a counted list of doubles: the byte size LIGGGHTS reads first,
// then the count, then the values (written by rank 0, which holds the file).
#ifndef CRUSH_LIGGGHTS_RESTART_RECORD_H
#define CRUSH_LIGGGHTS_RESTART_RECORD_H

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace crush::glue {

inline void write_counted_record(FILE *fp, const std::vector<double> &values) {
  const double count = static_cast<double>(values.size());
  const int bytes = static_cast<int>((values.size() + 1) * sizeof(double));
  std::fwrite(&bytes, sizeof(int), 1, fp);
  std::fwrite(&count, sizeof(double), 1, fp);
  std::fwrite(values.data(), sizeof(double), values.size(), fp);
}

// The values of a record written by write_counted_record: a pointer into buf and their count.
struct CountedRecord {
  const double *values;
  std::size_t count;
};
inline CountedRecord read_counted_record(const char *buf) {
  const auto *data = reinterpret_cast<const double *>(buf);
  return {data + 1, static_cast<std::size_t>(std::llround(data[0]))};
}

}  // namespace crush::glue

#endif
