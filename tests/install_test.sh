#!/usr/bin/env bash
# `cmake --install` into a temporary prefix and `cpack -G DEB`: the same files in both (binary,
# schema, man page, bash, zsh and fish completion), a man page that lists every command option and
# every rule, completion scripts that load in their shells, and a .deb that depends on the
# dlopened libraries.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

expected=(bin/armlint share/armlint/armature.schema.json share/man/man1/armlint.1
          share/bash-completion/completions/armlint share/zsh/vendor-completions/_armlint
          share/fish/vendor_completions.d/armlint.fish)

cmake --install "$build" --prefix "$work/prefix" >/dev/null
for f in "${expected[@]}"; do
  [ -f "$work/prefix/$f" ] || fail "cmake --install did not install $f"
done
prefix=$work/prefix
"$prefix/bin/armlint" --version | grep -qx "armlint [0-9.]*" || fail "--version"
cmp -s "$prefix/share/armlint/armature.schema.json" "$source/schemas/armature.schema.json" ||
  fail "the installed schema is not schemas/armature.schema.json"

# The man page: made from the same tables as --help and `armlint rules`.
man_page=$prefix/share/man/man1/armlint.1
head -1 "$man_page" | grep -q '^\.TH ARMLINT 1 ' || fail "no .TH line in armlint.1"
for code in $("$prefix/bin/armlint" rules | cut -c1-4); do
  grep -q "^\\\\fB$code\\\\fR" "$man_page" || fail "the man page does not list $code"
done
for option in $("$prefix/bin/armlint" help check | grep -o -- '--[a-z-]*' | sort -u); do
  [ "$option" = --help ] && continue
  grep -qF -- "${option//-/\\-}" "$man_page" || fail "the man page does not list check $option"
done
if command -v man >/dev/null; then
  man -l "$man_page" >/dev/null 2>"$work/man.err" || fail "man cannot format armlint.1"
  [ ! -s "$work/man.err" ] || { cat "$work/man.err"; fail "man warns about armlint.1"; }
fi

# The completion script loads, registers itself and completes.
completion=$prefix/share/bash-completion/completions/armlint
bash -n "$completion" || fail "the completion script is not valid bash"
got=$(bash -c 'source "$1"; complete -p armlint
  COMP_WORDS=(armlint check --severity ""); COMP_CWORD=3; _armlint; echo "${COMPREPLY[*]}"
  COMP_WORDS=(armlint ch); COMP_CWORD=1; _armlint; echo "${COMPREPLY[*]}"' _ "$completion")
grep -q '^complete .*-F _armlint armlint$' <<<"$got" || fail "complete -p armlint: $got"
grep -qx 'error warning info' <<<"$got" || fail "--severity does not complete: $got"
grep -qx 'check' <<<"$got" || fail "commands do not complete: $got"
# zsh and fish: their syntax, where the shell is installed.
if command -v zsh >/dev/null; then
  zsh -n "$prefix/share/zsh/vendor-completions/_armlint" || fail "_armlint is not valid zsh"
fi
if command -v fish >/dev/null; then
  fish -n "$prefix/share/fish/vendor_completions.d/armlint.fish" || fail "armlint.fish is not valid fish"
fi

# The .deb: the same files below /usr, and the dependencies.
command -v cpack >/dev/null && command -v dpkg-deb >/dev/null ||
  { echo "skipped the .deb: no cpack or dpkg-deb"; exit 77; }
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/package" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$work/package"/*.deb)
dpkg-deb -c "$deb" >"$work/contents"
for f in "${expected[@]}"; do
  grep -q " \./usr/$f\$" "$work/contents" || { cat "$work/contents"; fail "the .deb lacks /usr/$f"; }
done
depends=$(dpkg-deb -f "$deb" Depends)
for package in libgit2 libzip libc6; do
  grep -q "$package" <<<"$depends" || fail "the .deb does not depend on $package: $depends"
done
[ "$(dpkg-deb -f "$deb" Version)" = "$("$prefix/bin/armlint" --version | cut -d' ' -f2)" ] ||
  fail "the .deb's version is not armlint --version's"
echo "install and .deb: ${#expected[@]} files, Depends: $depends"
