#!/usr/bin/env bash
# cmake --install into a temporary prefix; a shipped scene run from another folder; the
# completion and desktop files; an outside project built against the installed package.
# usage: install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2") work=$(realpath -m "$3")
rm -rf "$work" && mkdir -p "$work/elsewhere"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/isoemp share/isoemp/scenes/golf_lwr4.json share/isoemp/robots/lwr4.urdf \
         share/isoemp/demos/golf_swing.csv share/isoemp/batches/golf_robots.json \
         include/isoemp/kinematics/robot_model.h include/isoemp/common/error.h \
         lib/cmake/isoemp/isoempConfig.cmake share/applications/isoemp.desktop \
         share/icons/hicolor/scalable/apps/isoemp.svg share/bash-completion/completions/isoemp \
         share/doc/isoemp/README.md share/doc/isoemp/docs/captures.md; do
  [ -e "$prefix/$f" ] || { echo "missing after install: $f"; exit 1; }
done
ls "$prefix"/lib/libisoemp.* >/dev/null
if command -v help2man >/dev/null; then
  man -l "$prefix/share/man/man1/isoemp.1" 2>/dev/null | grep -q "isoemp export" ||
    grep -q '^.SS isoemp export' "$prefix/share/man/man1/isoemp.1"
fi
if [ -d "$build/app/python/isoemp" ]; then
  # The module from the prefix, with Debian's interpreter, outside the build tree.
  (cd "$work/elsewhere" && PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import isoemp, os; assert isoemp.__file__.startswith('$prefix'), isoemp.__file__; \
assert isoemp.assets_dir() == os.path.normpath('$prefix/share/isoemp'), isoemp.assets_dir(); \
print('python:', isoemp.fk('robots/planar3r.urdf', [0, 0, 0])[0, 3])")
fi
grep -q '^Exec=isoemp edit' "$prefix/share/applications/isoemp.desktop"

# A shipped scene by its path inside share/isoemp, and by its name relative to the assets,
# from a folder that has nothing of isoemp.
cd "$work/elsewhere"
"$prefix/bin/isoemp" run "$prefix/share/isoemp/scenes/letter_a_planar3r.json" --updates 1 \
  --rollouts 4 --quiet --out by_path
"$prefix/bin/isoemp" run scenes/letter_a_planar3r.json --updates 1 --rollouts 4 --quiet --out by_name
cmp by_path/joints.csv by_name/joints.csv
grep -q "$prefix/share/isoemp/robots/planar3r.urdf" by_name/scene.json
[ -s by_name/joint_trajectory.yaml ]
# An output named like a shipped file is written here, never over the shipped one.
before=$(cksum <"$prefix/share/isoemp/demos/letter_a.csv")
"$prefix/bin/isoemp" import demos/letter_a.csv --resample 50 --out demos/letter_a.csv >/dev/null
[ "$(wc -l <demos/letter_a.csv)" -eq 51 ]
[ "$(cksum <"$prefix/share/isoemp/demos/letter_a.csv")" = "$before" ]

# Bash completion lists the subcommands and a command's options from the installed binary.
PATH="$prefix/bin:$PATH" bash -c '
  source "$1"
  COMP_WORDS=(isoemp ex); COMP_CWORD=1; _isoemp
  [ "$(printf "%s\n" "${COMPREPLY[@]}" | sort | tr "\n" " ")" = "experiment export " ] || { echo "completion: ${COMPREPLY[*]}"; exit 1; }
  COMP_WORDS=(isoemp export --fo); COMP_CWORD=2; _isoemp
  [ "${COMPREPLY[*]}" = "--format" ] || { echo "completion: ${COMPREPLY[*]}"; exit 1; }' \
  _ "$prefix/share/bash-completion/completions/isoemp"

# find_package(isoemp) and isoemp::engine from a project outside the tree.
# With the engine's compiler, and its sanitizer runtimes when the build is instrumented (the
# ASan tree of scripts/sanitize.sh): a static libisoemp.a needs them at link time.
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
link_flags=""
[ -n "$(cache ISOEMP_SANITIZE)" ] && link_flags="-fsanitize=$(cache ISOEMP_SANITIZE)"
[ "$(cache ISOEMP_FUZZ)" = ON ] && link_flags="$link_flags -fsanitize=fuzzer-no-link"
cmake -S "$source/tests/app/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" \
  -DCMAKE_EXE_LINKER_FLAGS="$link_flags" >"$work/consumer.log"
cmake --build "$work/consumer" >>"$work/consumer.log"
out=$("$work/consumer/consumer")
echo "$out"
[ "$out" = "consumer: 3 joints, tip at 1.200 0.000 0.000" ]
echo "install test passed"
