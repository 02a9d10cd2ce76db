#!/usr/bin/env bash
# check_binaries.sh KNEEWALK KNEEWALK_DRAW: the physics binary needs none of the drawing stack
# (Cairo, Pango, OSMesa/LLVM, libav); the drawing binary links them (so this test can fail).
set -u
physics=$(ldd "$1") || { echo "FAIL: ldd $1"; exit 1; }
draw=$(ldd "$2") || { echo "FAIL: ldd $2"; exit 1; }
fail=0
if grep -E 'libcairo|libpango|libOSMesa|libLLVM|libavcodec|libavformat|libswscale' <<<"$physics"; then
  echo "FAIL: $1 loads the drawing stack (above)"; fail=1
fi
for lib in libcairo libOSMesa libavcodec; do
  grep -q "$lib" <<<"$draw" || { echo "FAIL: $2 does not link $lib"; fail=1; }
done
echo "kneewalk loads $(wc -l <<<"$physics") shared objects, kneewalk-draw $(wc -l <<<"$draw")"
exit $fail
