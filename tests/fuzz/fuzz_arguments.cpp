// libFuzzer target: our styles' argument parsing (src/model/arguments.h) on arbitrary words. The
// input is split into words at spaces; each keyword is read as the fixes read theirs (a number in
// a range, an integer, a choice, yes/no, several values). A refusal must be std::invalid_argument
// with a message naming the keyword; nothing else may escape, crash or overflow.
#include "model/arguments.h"

#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  using namespace crush::args;
  std::vector<std::string> words;
  std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
  for (std::string w; in >> w;) words.push_back(w);
  try {
    for (KeywordArgs a(words); !a.done();) {
      const std::string key = a.keyword();
      int n = 1;
      switch (key.empty() ? 0 : key[0] % 6) {
        case 0: real(key, a.value(), Range::above(0.0), "m"); break;
        case 1: real(key, a.value(), Range{-1.0, 1.0, true, false}); break;
        case 2: integer(key, a.value(), 1, 1000); break;
        case 3: choice(key, a.value(), {"yes", "no", "adapt"}); break;
        case 4: yes_no(key, a.value()); break;
        default:
          n = 3;
          for (int k = 0; k < n; ++k) real(key, a.value(k), Range::any());
      }
      a.next(n);
    }
  } catch (const std::invalid_argument &e) {
    if (std::string(e.what()).find("keyword") == std::string::npos) std::abort();
  }
  return 0;
}
