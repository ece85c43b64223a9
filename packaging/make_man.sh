#!/usr/bin/env bash
# isoemp.1 from the program's own --help (help2man), with every command's --help as a
# section, so the man page says what the program says. usage: make_man.sh ISOEMP OUT
set -euo pipefail
isoemp=$1 out=$2
# Called by its bare name, so that the usage lines say "isoemp", not the build path.
export PATH="$(cd "$(dirname "$isoemp")" && pwd):$PATH"
isoemp=isoemp
include=$(mktemp)
trap 'rm -f "$include"' EXIT
subcommands() { "$@" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1}'; }
escape() { sed -e 's/\\/\\e/g' -e 's/^[.'"'"']/\\\&&/'; }
{
  echo "[COMMANDS]"
  for c in $(subcommands "$isoemp"); do
    echo ".SS isoemp $c"
    echo ".nf"
    "$isoemp" "$c" --help | sed '1,/^Usage:/{/^Usage:/!d}' | escape
    echo ".fi"
    if [ "$c" = bench ]; then
      for s in $(subcommands "$isoemp" bench); do
        echo ".SS isoemp bench $s"
        echo ".nf"
        "$isoemp" bench "$s" --help | escape
        echo ".fi"
      done
    fi
  done
  echo "[FILES]"
  echo "PREFIX/share/isoemp: the shipped robots, demos, scenes and batches; a file argument"
  echo "that is not found from the current folder is looked up there."
  echo "[SEE ALSO]"
  echo "The user guide of isoemp (README.md and docs/, installed in PREFIX/share/doc/isoemp): scene keys,"
  echo "result files, captures, the editor, batches, the ROS export, the Python module."
} >"$include"
help2man --no-info --no-discard-stderr --name "map a human demonstration onto a robot arm (ISOEMP)" \
  --section 1 --include "$include" --output "$out" "$isoemp"
