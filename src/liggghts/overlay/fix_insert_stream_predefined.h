/* Replacement for Debian's packaging stub of fix_insert_stream_predefined.h (LIGGGHTS 3.8.0).
   The stub derives from FixInsertStream without including it; pair_gran_base.h only needs the
   class to exist with has_inserted() (inherited from FixInsert) and copy_history(). The library
   contains no such fix style, so none of this code runs. */
#ifndef CRUSH_OVERLAY_FIX_INSERT_STREAM_PREDEFINED_H
#define CRUSH_OVERLAY_FIX_INSERT_STREAM_PREDEFINED_H

#include "fix_insert_stream.h"

namespace LAMMPS_NS {

class FixInsertStreamPredefined : public FixInsertStream {
 public:
  void copy_history(const int, const int, double *const) const {}
};

}  // namespace LAMMPS_NS

#endif
