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

# What a commit most often breaks: a model's elements cut (its armature's M602), an ASM's
# start_state, each caught on a commit of that file alone; a harmless edit passes.
mkdir -p "$repo/assets/mod/asms/block"
cat > "$repo/assets/mod/asms/block/good.json" <<'JSON'
{"parameters": {}, "clips": {"idle": "mod:block/good@open"}, "states": ["idle"],
 "transitions": {}, "start_state": "idle"}
JSON
git add . && git commit -qm "asm" --no-verify
pre-commit install -q >/dev/null 2>&1 || true
hook() {  # runs the hook on the staged files, as a commit would
  pre-commit try-repo "$project" armlint >"$work/out" 2>&1
}
echo "{\"elements\": [$cube]}" > "$repo/assets/mod/models/block/good.json"
git add assets/mod/models/block/good.json
if hook; then echo "FAIL: cutting a model's elements passed"; cat "$work/out"; exit 1; fi
grep -q "armatures/block/good.json:[0-9]*:[0-9]*: error\[M602\]" "$work/out" ||
  { echo "FAIL: no M602 in the armature for the cut model"; cat "$work/out"; exit 1; }
git checkout -q -- . && git reset -q
sed -i 's/"start_state": "idle"/"start_state": "gone"/' "$repo/assets/mod/asms/block/good.json"
git add assets/mod/asms/block/good.json
if hook; then echo "FAIL: an unknown start_state passed"; cat "$work/out"; exit 1; fi
grep -q "asms/block/good.json:[0-9]*:[0-9]*: error\[A701\]" "$work/out" ||
  { echo "FAIL: no A701 for the ASM"; cat "$work/out"; exit 1; }
git checkout -q -- . && git reset -q
echo "{\"elements\": [$cube, $cube, $cube, $cube], \"textures\": {}}" > "$repo/assets/mod/models/block/good.json"
git add assets/mod/models/block/good.json
if ! hook; then echo "FAIL: a harmless model edit failed"; cat "$work/out"; exit 1; fi
echo "pre-commit hook: fails on the bad file, on a cut model and on a broken ASM; passes after the fix and on a harmless edit"
