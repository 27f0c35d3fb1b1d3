#!/usr/bin/env bash
# Every installed header compiles on its own: a translation unit that includes only it, with the
# include paths a consumer of the installed packages has and nothing precompiled. The libraries
# build with the standard and Eigen headers precompiled (MSK_PRECOMPILED_HEADERS), which would
# hide a header that uses std::vector or Eigen without including it; this check would not.
#
#   scripts/check_headers.sh [CXX]      (default c++; a CTest of the default suite, label "install")
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cxx="${1:-c++}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# What the packages give a consumer (their INTERFACE definitions and include paths).
flags=(-std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -DEIGEN_NO_DEBUG -DMSK_VERSION_STRING='"0"' -DPHRI_VERSION_STRING='"0"'
  -isystem /usr/include/eigen3 -isystem /usr/include/coin)
for lib in libbase libmsk libphri libtrial libview; do flags+=(-I "$here/$lib/include"); done
headers=()
for lib in libbase libmsk libphri libtrial libview; do
  while IFS= read -r h; do headers+=("$h"); done < <(cd "$here/$lib/include" && find . -name '*.hpp' | sed 's|^\./||' | sort)
done
printf '%s\n' "${flags[@]}" > "$work/flags"
check() {  # one header: 0 if it compiles alone, else its first errors on stderr
  local h="$1" tu flags
  mapfile -t flags < "$work/flags"
  tu="$work/$(echo "$h" | tr '/.' '__').cpp"
  printf '#include "%s"\n' "$h" > "$tu"
  if ! "$cxx" "${flags[@]}" "$tu" 2> "$tu.err"; then
    echo "check_headers: $h does not compile on its own:" >&2
    head -5 "$tu.err" >&2
    return 1
  fi
}
export -f check
export cxx work
if ! printf '%s\n' "${headers[@]}" | xargs -P "$(nproc)" -I{} bash -c 'check "$1"' _ {}; then
  echo "check_headers: some of the ${#headers[@]} installed headers do not compile on their own" >&2
  exit 1
fi
echo "check_headers: all ${#headers[@]} installed headers compile on their own"
