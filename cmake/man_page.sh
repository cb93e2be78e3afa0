#!/usr/bin/env bash
# Writes swarmbox.1 with help2man from the program's own --help, one section per command (their
# --help too): `man swarmbox` says what `swarmbox CMD --help` says. Usage: man_page.sh PROGRAM OUT
set -euo pipefail
program=$1 out=$2
include=$(mktemp)
trap 'rm -f "$include"' EXIT
{
  echo "[COMMANDS]"
  for command in run check graph sweep merge compare test; do
    echo ".SS $command"
    echo ".nf"
    # roff: a backslash or a line starting with . or ' would be read as markup
    "$program" "$command" --help | sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"
    echo ".fi"
  done
  echo "[SEE ALSO]"
  echo "README.md and docs/ of the swarmbox sources; \`swarmbox completion bash\` for shell completion."
} > "$include"
help2man --no-info --no-discard-stderr --name "a 2-D multi-robot simulator on Box2D" --include "$include" \
  --output "$out" "$program"
