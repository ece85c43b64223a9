#!/usr/bin/env bash
# cpack -G DEB: the package holds the program, the assets, the engine's package files, the
# desktop entry and completion, and depends on Debian runtime packages.
# usage: deb_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1") work=$(realpath -m "$2")
rm -rf "$work" && mkdir -p "$work"
cd "$work"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log"
deb=$(ls "$work"/isoemp_*.deb)
echo "built $(basename "$deb")"
dpkg-deb -c "$deb" | awk '{print $6}' >"$work/contents.txt"
for f in ./usr/bin/isoemp ./usr/share/isoemp/scenes/golf_lwr4.json \
         ./usr/share/isoemp/robots/lwr4.urdf ./usr/share/isoemp/demos/golf_swing.csv \
         ./usr/include/isoemp/kinematics/robot_model.h ./usr/lib/cmake/isoemp/isoempConfig.cmake \
         ./usr/share/applications/isoemp.desktop ./usr/share/icons/hicolor/scalable/apps/isoemp.svg \
         ./usr/share/bash-completion/completions/isoemp; do
  grep -qxF "$f" "$work/contents.txt" || { echo "not in the package: $f"; exit 1; }
done
if command -v help2man >/dev/null; then
  grep -qxF ./usr/share/man/man1/isoemp.1 "$work/contents.txt" || { echo "no man page"; exit 1; }
fi
if [ -d "$build/app/python/isoemp" ]; then
  grep -q '^./usr/lib/python3/dist-packages/isoemp/_isoemp.*\.so$' "$work/contents.txt" ||
    { echo "no Python module in the package"; exit 1; }
fi
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in libc6 libstdc++6 liburdfdom-model libassimp5 libosmesa6 libglfw3; do
  echo "$depends" | grep -q "\b$p" || { echo "Depends lacks $p"; exit 1; }
done
# Runtime packages only: no -dev package is needed to run the program.
if echo "$depends" | grep -q -- '-dev'; then echo "Depends names a -dev package"; exit 1; fi
echo "deb test passed"
