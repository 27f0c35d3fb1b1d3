#pragma once
// What every harness shares: the fuzzer's bytes as a string, or as a file for the readers that
// take a path (each process writes its own, in memory-backed /dev/shm when there is one), and
// the rule that a reader may refuse an input only with its own error type.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace fuzz {

inline std::string Text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

/// The bytes written to a per-process file with the given extension; returns its path.
inline std::string File(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/msk_fuzz_" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace fuzz
