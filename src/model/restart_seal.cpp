#include "model/restart_seal.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace crush {
namespace {

constexpr char kOpen[9] = "CRUSHRS1";
constexpr char kClose[9] = "CRUSHEND";

// FNV-1a, 64 bits, over the first `size` bytes of the stream.
std::uint64_t hash_of(std::istream &in, std::uint64_t size) {
  std::uint64_t h = 14695981039346656037ull;
  std::vector<char> buffer(1 << 16);
  while (size > 0) {
    const std::uint64_t n = std::min<std::uint64_t>(size, buffer.size());
    in.read(buffer.data(), static_cast<std::streamsize>(n));
    if (in.gcount() != static_cast<std::streamsize>(n)) throw std::runtime_error("short read");
    for (std::uint64_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    size -= n;
  }
  return h;
}

}  // namespace

void seal_restart_file(const std::string &path, const std::string &identity) {
  std::uint64_t size = 0;
  {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error("cannot read the restart file " + path + " to seal it");
    size = static_cast<std::uint64_t>(in.tellg());
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out << identity;
    if (!out.flush()) throw std::runtime_error("cannot write the seal of the restart file " + path);
  }
  std::ifstream in(path, std::ios::binary);
  const std::uint64_t hash = hash_of(in, size + identity.size());
  in.close();
  char seal[kRestartSealBytes];
  std::memcpy(seal, kOpen, 8);
  std::memcpy(seal + 8, &size, 8);
  std::memcpy(seal + 16, &hash, 8);
  std::memcpy(seal + 24, kClose, 8);
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(seal, kRestartSealBytes);
  if (!out.flush()) throw std::runtime_error("cannot write the seal of the restart file " + path);
}

std::string check_restart_seal(const std::string &path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::invalid_argument("cannot read '" + path + "'");
  const std::uint64_t total = static_cast<std::uint64_t>(in.tellg());
  if (total == 0) throw std::invalid_argument("'" + path + "' is empty (0 bytes)");
  const std::string no_seal = "'" + path + "' is cut short or not a restart file of liggghts-crush (no seal at its end)";
  if (total < static_cast<std::uint64_t>(kRestartSealBytes)) throw std::invalid_argument(no_seal);
  char seal[kRestartSealBytes];
  in.seekg(static_cast<std::streamoff>(total - kRestartSealBytes));
  in.read(seal, kRestartSealBytes);
  if (!in || std::memcmp(seal, kOpen, 8) != 0 || std::memcmp(seal + 24, kClose, 8) != 0)
    throw std::invalid_argument(no_seal);
  std::uint64_t size = 0, hash = 0;
  std::memcpy(&size, seal + 8, 8);
  std::memcpy(&hash, seal + 16, 8);
  const std::uint64_t sealed = total - kRestartSealBytes;
  if (size > sealed || sealed - size > 65536)
    throw std::invalid_argument("'" + path + "' is damaged: its seal says " + std::to_string(size) +
                                " bytes of restart data, the file holds " + std::to_string(sealed));
  in.seekg(0);
  if (hash_of(in, sealed) != hash) throw std::invalid_argument("'" + path + "' is damaged: its checksum differs from its seal's");
  std::string identity(sealed - size, '\0');
  in.seekg(static_cast<std::streamoff>(size));
  in.read(identity.data(), static_cast<std::streamsize>(identity.size()));
  return identity;
}

std::string identity_value(const std::string &identity, const std::string &key) {
  std::istringstream lines(identity);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

}  // namespace crush
