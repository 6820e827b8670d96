#!/usr/bin/env bash
# The pre-commit hook for real: a temporary git repository with one good and one bad armature,
# `pre-commit try-repo <project> armlint --all-files` fails on the bad file with armlint's
# diagnostic, and passes once the file is fixed.
# Usage: precommit_test.sh PROJECT_DIR ARMLINT_BINARY_DIR
set -euo pipefail
project=$1
export PATH="$2:$PATH"
command -v pre-commit >/dev/null || { echo "skipped: pre-commit is not installed"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export PRE_COMMIT_HOME="$work/cache" HOME="$work"
git config --global user.email test@example.invalid
git config --global user.name test
git config --global init.defaultBranch main
git config --global --add safe.directory '*'
repo="$work/mod"
mkdir -p "$repo/assets/mod/armatures/block" "$repo/assets/mod/models/block"
cp "$project/samples/good/chest_lid.json" "$repo/assets/mod/armatures/block/good.json"
cp "$project/samples/bad/unknown-variable.json" "$repo/assets/mod/armatures/block/bad.json"
# Their models (pre-commit passes only the armatures; armlint reads the models from disk).
cube='{"from": [0, 0, 0], "to": [16, 16, 16]}'
for name in good bad; do
  echo "{\"elements\": [$cube, $cube, $cube, $cube]}" > "$repo/assets/mod/models/block/$name.json"
done
cd "$repo"
git init -q
git add .
git commit -qm "armatures"

if pre-commit try-repo "$project" armlint --all-files >"$work/out1" 2>&1; then
  echo "FAIL: the hook passed on a bad armature"; cat "$work/out1"; exit 1
fi
grep -q "bad.json:[0-9]*:[0-9]*: error\[V401\]" "$work/out1" ||
  { echo "FAIL: no V401 diagnostic in the hook's output"; cat "$work/out1"; exit 1; }
if grep -q "good.json:[0-9]*:[0-9]*:" "$work/out1"; then
  echo "FAIL: the good file was reported"; cat "$work/out1"; exit 1
fi

cp "$project/samples/good/door.json" "$repo/assets/mod/armatures/block/bad.json"
git add . && git commit -qm "fix"
if ! pre-commit try-repo "$project" armlint --all-files >"$work/out2" 2>&1; then
  echo "FAIL: the hook failed after the fix"; cat "$work/out2"; exit 1
fi
echo "pre-commit hook: fails on the bad file, passes after the fix"
