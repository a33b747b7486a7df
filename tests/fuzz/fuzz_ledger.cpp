// libFuzzer target: the readers of ledger.csv, shapes.csv and events.csv (src/model/ledger.h) on
// arbitrary bytes. The first byte picks the reader; a reader may refuse the input only with
// std::runtime_error (naming file:line), never crash, hang or read out of bounds.
#include "model/ledger.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/crush_fuzz_ledger_" + std::to_string(getpid()) + ".csv";
  if (FILE *f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  }
  try {
    switch (data[0] % 3) {
      case 0: {
        const crush::Ledger ledger = crush::read_ledger(path);
        (void)ledger.header.number("e_dissipated");
        break;
      }
      case 1: (void)crush::read_shapes(path); break;
      default: (void)crush::read_events(path); break;
    }
  } catch (const std::runtime_error &) {
  }
  return 0;
}
