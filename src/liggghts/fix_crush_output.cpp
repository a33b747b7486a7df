#include "liggghts/fix_crush_output.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <limits>
#include <stdexcept>

#include "atom.h"
#include "comm.h"
#include "dump.h"
#include "error.h"
#include "input.h"
#include "lmptype.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "update.h"
#include "variable.h"

#include "model/arguments.h"
#include "model/ledger.h"

namespace LAMMPS_NS {

namespace {

[[noreturn]] void bad_argument(Error *error, const std::string &message) {
  error->all(FLERR, ("fix crush/output: " + message).c_str());
  std::abort();
}

const char *const kUsage =
    "use fix ID group crush/output interval DT [offset T] [file|append FILE] [title TEXT] [row TEXT] "
    "[digits N] [peak f_ID|f_ID[N]|v_NAME] [dump DUMP-ID PATTERN PVD]... [resume yes|no]";

// The folder of a path with its trailing '/', or "" for a bare file name.
std::string folder_of(const std::string &path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// `path` relative to `folder` when it lies inside it (the usual case: vtk/ beside the .pvd).
std::string relative_to(const std::string &path, const std::string &folder) {
  if (!folder.empty() && path.compare(0, folder.size(), folder) == 0) return path.substr(folder.size());
  return path;
}

}  // namespace

FixCrushOutput::FixCrushOutput(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  try {
    read_arguments(std::vector<std::string>(arg + 3, arg + narg));
  } catch (const std::invalid_argument &e) {
    bad_argument(error, e.what());
  }
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
  if (!row_.empty()) {
    max_copy_ = max_work_ = static_cast<int>(row_.size()) + 1;
    copy_ = static_cast<char *>(memory->smalloc(max_copy_, "crush/output:copy"));
    work_ = static_cast<char *>(memory->smalloc(max_work_, "crush/output:work"));
  }
  if (!file_.empty() && comm->me == 0) {
    fp_ = std::fopen(file_.c_str(), append_ ? "a" : "w");
    if (!fp_) bad_argument(error, (append_ ? "keyword append: cannot open " : "keyword file: cannot open ") + file_);
    if (!title_.empty()) std::fprintf(fp_, "%s\n", title_.c_str());
    std::fflush(fp_);
  }
}

FixCrushOutput::~FixCrushOutput() {
  if (fp_) std::fclose(fp_);
  memory->sfree(copy_);
  memory->sfree(work_);
}

void FixCrushOutput::read_arguments(const std::vector<std::string> &words) {
  using namespace crush::args;
  bool interval_given = false;
  for (KeywordArgs a(words, {"dump"}); !a.done();) {
    const std::string key = a.keyword();
    int nvalues = 1;
    if (key == "interval") {
      schedule_ = crush::OutputSchedule(real(key, a.value(), Range::above(0.0), "s"));
      interval_given = true;
    } else if (key == "offset") {
      offset_ = real(key, a.value(), Range::any(), "s");
    } else if (key == "file" || key == "append") {
      file_ = a.value();
      append_ = key == "append";
    } else if (key == "title") {
      title_ = a.value();
    } else if (key == "row") {
      row_ = a.value();
    } else if (key == "digits") {
      digits_ = integer(key, a.value(), 1, 17);
    } else if (key == "peak") {
      peak_name_ = a.value();
      if (peak_name_.rfind("f_", 0) != 0 && peak_name_.rfind("v_", 0) != 0)
        throw std::invalid_argument("keyword peak: '" + peak_name_ +
                                    "' is not allowed; allowed is f_ID, f_ID[N] or v_NAME");
    } else if (key == "resume") {
      const std::string v = choice(key, a.value(), {"yes", "no", "1", "0"});
      resume_ = v == "yes" || v == "1";
    } else if (key == "dump") {
      nvalues = 3;
      a.need(nvalues);
      dumps_.push_back({a.value(0), a.value(1), a.value(2), -1, {}});
    } else {
      throw std::invalid_argument(
          unknown_keyword(key, {"interval", "offset", "file", "append", "title", "row", "digits", "peak", "dump", "resume"}));
    }
    a.next(nvalues);
  }
  if (!interval_given) throw std::invalid_argument(std::string("missing keyword interval; ") + kUsage);
  if (!row_.empty() && file_.empty()) throw std::invalid_argument("keyword row needs keyword file or append");
}

int FixCrushOutput::setmask() { return FixConst::END_OF_STEP; }

// The peak's source and the dumps, found again at every run (fixes and dumps may have been
// redefined); the dumps' own interval is set to never.
void FixCrushOutput::init() {
  if (!peak_name_.empty()) {
    std::string name = peak_name_.substr(2);
    if (peak_name_[0] == 'v') {
      peak_variable_ = input->variable->find(const_cast<char *>(name.c_str()));
      if (peak_variable_ < 0 || !input->variable->equalstyle(peak_variable_))
        bad_argument(error, "keyword peak: " + peak_name_ + " is not an equal-style variable");
    } else {
      peak_index_ = 0;
      if (const std::size_t open = name.find('['); open != std::string::npos) {
        peak_index_ = static_cast<int>(std::strtol(name.c_str() + open + 1, nullptr, 10));
        name = name.substr(0, open);
      }
      peak_fix_ = modify->find_fix(name.c_str());
      if (peak_fix_ < 0) bad_argument(error, "keyword peak: no fix with ID " + name);
      const Fix *f = modify->fix[peak_fix_];
      if (peak_index_ == 0 ? !f->scalar_flag : (!f->vector_flag || peak_index_ > f->size_vector))
        bad_argument(error, "keyword peak: fix " + name + " has no global " +
                                (peak_index_ == 0 ? std::string("scalar") : "vector element " + std::to_string(peak_index_)));
    }
  }
  for (DumpOutput &d : dumps_) {
    d.index = -1;
    for (int i = 0; i < output->ndump; ++i)
      if (d.id == output->dump[i]->id) d.index = i;
    if (d.index < 0) bad_argument(error, "keyword dump: no dump with ID " + d.id);
    output->every_dump[d.index] = MAXSMALLINT;
  }
}

double FixCrushOutput::clock() const {
  return update->atime + (update->ntimestep - update->atimestep) * update->dt + offset_;
}

double FixCrushOutput::peak_source() const {
  if (peak_variable_ >= 0) return input->variable->compute_equal(peak_variable_);
  Fix *f = modify->fix[peak_fix_];
  return peak_index_ == 0 ? f->compute_scalar() : f->compute_vector(peak_index_ - 1);
}

// The schedule starts at the first run; a dump that Output::setup writes at this step (step 0 of
// the first run: every step count is a multiple of "never") goes into the collection.
void FixCrushOutput::setup(int) {
  const double t = clock();
  if (!started_) {
    schedule_.start(t);
    started_ = true;
    if (resume_)
      for (DumpOutput &d : dumps_) {
        std::ifstream in(d.pvd);
        std::stringstream text;
        text << in.rdbuf();
        for (const crush::CollectionEntry &e : crush::read_pvd_collection(text.str()))
          if (e.time < t - 1e-9 * schedule_.interval()) d.entries.push_back(e);
      }
  }
  for (DumpOutput &d : dumps_) {
    const bigint step = update->ntimestep;
    if (atom->natoms == 0) {
      output->last_dump[d.index] = step;  // Output::setup, which comes next, writes no empty frame
      continue;
    }
    if (step % output->every_dump[d.index] == 0 && output->last_dump[d.index] != step) {
      d.entries.push_back({t, relative_to(crush::dump_file_name(d.pattern, step), folder_of(d.pvd))});
      write_collection(d);
      if (schedule_.due(t)) schedule_.written(t);
    }
  }
}

void FixCrushOutput::end_of_step() {
  if (peak_fix_ >= 0 || peak_variable_ >= 0) {
    const double value = peak_source();
    peak_ = peak_fresh_ ? value : std::max(peak_, value);
    peak_fresh_ = false;
  }
  const double t = clock();
  if (!schedule_.due(t)) return;
  if (!row_.empty()) write_row();
  for (DumpOutput &d : dumps_) dump_now(d, t);
  peak_fresh_ = true;
  schedule_.written(t);
}

double FixCrushOutput::compute_scalar() { return peak_; }

void FixCrushOutput::write_row() {
  modify->clearstep_compute();
  std::strcpy(copy_, row_.c_str());
  input->substitute(copy_, work_, max_copy_, max_work_, 0);
  modify->addstep_compute(update->ntimestep + 1);
  if (fp_) {
    std::fprintf(fp_, "%s\n", digits_ > 0 ? crush::rounded_row(copy_, digits_).c_str() : copy_);
    std::fflush(fp_);
  }
}

// The dump writes in this step (Output::write runs after end_of_step when output->next is now).
void FixCrushOutput::dump_now(DumpOutput &d, double t) {
  const bigint step = update->ntimestep;
  if (output->last_dump[d.index] == step || atom->natoms == 0) return;
  output->next_dump[d.index] = step;
  output->next_dump_any = std::min(output->next_dump_any, step);
  output->next = std::min(output->next, step);
  d.entries.push_back({t, relative_to(crush::dump_file_name(d.pattern, step), folder_of(d.pvd))});
  write_collection(d);
}

void FixCrushOutput::write_collection(const DumpOutput &d) const {
  if (comm->me != 0) return;
  try {
    crush::write_text_atomically(d.pvd, crush::pvd_collection(d.entries));
  } catch (const std::exception &e) {
    error->one(FLERR, ("fix crush/output: " + std::string(e.what())).c_str());
  }
}

}  // namespace LAMMPS_NS
