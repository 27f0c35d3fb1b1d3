#pragma once
namespace msk {
/// The toolkit's version, "major.minor.patch".
inline const char* version() { return MSK_VERSION_STRING; }
}  // namespace msk
