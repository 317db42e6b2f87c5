#!/usr/bin/env bash
# Packs the grader into one portable tar.gz that runs on any x86-64 Linux from any folder, needing nothing
# from the system it lands on (Gradescope's Ubuntu 22.04 image, a CI runner, an empty chroot):
#
#   shader-grader/bin/grader, bin/grader-worker   static launchers (scripts/bundle/launcher.cpp): they start
#                                                 libexec/<name> through the bundled dynamic loader with
#                                                 --library-path lib, so only the bundle's libraries load
#   shader-grader/libexec/grader, grader-worker   the executables, as built, and grader_image.so, the
#                                                 pictures' module grader loads for report.html
#   shader-grader/lib/                            every shared library they load (ldd's closure: glibc and
#                                                 the loader, libstdc++, OSMesa with llvmpipe and LLVM,
#                                                 glslang, OpenImageIO and its ~250 libraries, libarchive...),
#                                                 lib/locale/C.utf8 and lib/gconv (what glibc loads at run
#                                                 time for the archive intake's C.UTF-8 locale and iconv)
#   shader-grader/share/doc/<package>/copyright   the Debian copyright file of every package a file came from
#   shader-grader/VERSION, README                 what was packed, and how to run it
#
#   scripts/make-bundle.sh [--build-dir DIR] OUT.tar.gz
#
# DIR holds a configured build (default: build/default, configured and built here with the default preset
# when it lacks the executables). The archive is reproducible: sorted names, no owners, times at 0.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
build_dir=""
if [ "${1:-}" = "--build-dir" ]; then
  build_dir="$2"
  shift 2
fi
out="${1:?usage: scripts/make-bundle.sh [--build-dir DIR] OUT.tar.gz}"
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac

if [ -z "$build_dir" ]; then
  build_dir="$repo/build/default"
  if [ ! -x "$build_dir/grader/app/grader" ] || [ ! -x "$build_dir/grader/app/grader-worker" ] ||
     [ ! -f "$build_dir/grader/app/grader_image.so" ]; then
    (cd "$repo" && cmake --preset default >/dev/null && cmake --build --preset default --target grader grader-worker)
  fi
fi
for exe in grader grader-worker grader_image.so; do
  [ -e "$build_dir/grader/app/$exe" ] || { echo "make-bundle: no $build_dir/grader/app/$exe: build it first" >&2; exit 2; }
done

staging="$(mktemp -d)"
trap 'rm -rf "$staging"' EXIT
root="$staging/shader-grader"
mkdir -p "$root/bin" "$root/libexec" "$root/lib" "$root/share/doc"

cp "$build_dir/grader/app/grader" "$build_dir/grader/app/grader-worker" "$build_dir/grader/app/grader_image.so" \
  "$root/libexec/"
strip --strip-unneeded "$root/libexec/grader" "$root/libexec/grader-worker" "$root/libexec/grader_image.so"

# The libraries: every path ldd resolves for the executables and the module, under the name each asks for.
declare -A sources=()
for exe in "$root/libexec/grader" "$root/libexec/grader-worker" "$root/libexec/grader_image.so"; do
  if ldd "$exe" | grep -q "not found"; then
    echo "make-bundle: a library of $exe is missing:" >&2
    ldd "$exe" | grep "not found" >&2
    exit 2
  fi
  while read -r name path; do
    sources["$name"]="$path"
  done < <(ldd "$exe" | awk '$2 == "=>" && $3 ~ /^\// { print $1, $3 }')
done
for name in "${!sources[@]}"; do
  cp -L "${sources[$name]}" "$root/lib/$name"
done
loader="$(ldd "$root/libexec/grader" | awk '$1 ~ /ld-linux/ { print $1 }')"
cp -L "$loader" "$root/lib/ld-linux-x86-64.so.2"
chmod 755 "$root/lib/ld-linux-x86-64.so.2"

# What glibc opens at run time beyond the libraries (measured with strace on `check` and `grade` of an
# archive): the C.UTF-8 locale and the iconv converters. The launcher points LOCPATH and GCONV_PATH here.
mkdir -p "$root/lib/locale"
cp -r /usr/lib/locale/C.utf8 "$root/lib/locale/C.utf8"
gconv_dir="$(dirname "$(find /usr/lib /lib -name gconv-modules -path '*gconv*' -print -quit)")"
mkdir -p "$root/lib/gconv"
cp -r "$gconv_dir"/. "$root/lib/gconv/"
rm -f "$root/lib/gconv/gconv-modules.cache"  # names the system's paths; without it glibc reads gconv-modules

# The launchers: static, so they run before any library is found.
c++ -static -O2 -std=c++20 -o "$root/bin/grader" "$repo/scripts/bundle/launcher.cpp"
strip "$root/bin/grader"
cp "$root/bin/grader" "$root/bin/grader-worker"

# Licences: the Debian copyright file of each package that shipped a bundled file.
declare -A packages=()
for file in "${sources[@]}" "$loader" /usr/lib/locale/C.utf8/LC_CTYPE "$gconv_dir/gconv-modules"; do
  real="$(readlink -f "$file")"
  package="$(dpkg -S "$real" 2>/dev/null | head -1 | cut -d: -f1 || true)"
  [ -n "$package" ] && packages["$package"]=1
done
for package in "${!packages[@]}"; do
  if [ -f "/usr/share/doc/$package/copyright" ]; then
    mkdir -p "$root/share/doc/$package"
    cp "/usr/share/doc/$package/copyright" "$root/share/doc/$package/"
  fi
done

commit="$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)"
{
  echo "shader-grader $(sed -n 's/^project(shader_grader VERSION \([0-9.]*\).*/\1/p' "$repo/CMakeLists.txt") (commit $commit)"
  echo "built on $(. /etc/os-release && echo "$PRETTY_NAME"), $(ldd --version | head -1)"
  echo "libraries: $(ls "$root/lib" | grep -c '\.so')"
} >"$root/VERSION"
cat >"$root/README" <<'EOF'
shader-grader, packed to run on any x86-64 Linux without installing anything.

  shader-grader/bin/grader check SUBMISSION          one student's shader
  shader-grader/bin/grader grade CLASS --out DIR     a whole class
  shader-grader/bin/grader --help

bin/grader and bin/grader-worker are static launchers: they start libexec/<name> through the bundled
dynamic loader (lib/ld-linux-x86-64.so.2) with the bundled libraries only. Link bin/grader anywhere
(/usr/local/bin/grader): it finds the bundle through /proc/self/exe, so /proc must be mounted.
share/doc/ holds the copyright files of the Debian packages the libraries come from.
EOF

mkdir -p "$(dirname "$out")"
tar --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -C "$staging" -cf - shader-grader | gzip -n >"$out.tmp"
mv -f "$out.tmp" "$out"
echo "make-bundle: wrote $out ($(du -h "$out" | cut -f1); $(ls "$root/lib" | grep -c '\.so') libraries, $(du -sh "$root" | cut -f1) unpacked)"
