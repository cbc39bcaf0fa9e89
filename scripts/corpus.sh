#!/usr/bin/env bash
# The parts corpus (data/corpus/parts.tsv): extracts each part's source file from its Debian
# package (apt-get download + dpkg -x: nothing is installed), checks its sha256 against the
# manifest (a mismatch stops everything) and converts it to DIR/NAME.stl. Idempotent: a part
# whose STL was made from the same checksum and conversion is left alone; packages are
# downloaded once into DIR/debs.
#
#   scripts/corpus.sh [--ci] [DIR]     DIR defaults to build/corpus
#
# --ci: only the parts marked ci (small STL files from netgen-doc and gmsh-doc, about 5 MB of
# packages, no mesher), as .ci/run and scripts/test.sh need. CAD parts (convert gmsh) need
# gmsh's python module; it is installed (python3-gmsh) when missing and we are root.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
manifest="$root/data/corpus/parts.tsv"
ci=0
if [[ "${1:-}" == "--ci" ]]; then ci=1; shift; fi
dir="${1:-$root/build/corpus}"
mkdir -p "$dir/debs" "$dir/pkgs"
dir="$(cd "$dir" && pwd)"

die() { echo "corpus.sh: $*" >&2; exit 1; }

# Extracts PACKAGE (version VERSION if the mirror still has it, else its current version:
# the files' checksums decide whether that is acceptable) into $dir/pkgs/PACKAGE once.
extract() {
  local pkg="$1" ver="$2" deb
  [[ -f "$dir/pkgs/$pkg/.extracted" ]] && return 0
  deb="$(ls "$dir/debs/${pkg}_"*.deb 2>/dev/null | head -n1 || true)"
  if [[ -z "$deb" ]]; then
    ( cd "$dir/debs" &&
      { apt-get download -q "$pkg=$ver" > /dev/null 2>&1 ||
        { [[ $EUID -eq 0 ]] && apt-get update -q > /dev/null 2>&1 && apt-get download -q "$pkg=$ver" > /dev/null 2>&1; } ||
        { echo "corpus.sh: $pkg $ver is not on the mirror; trying its current version" >&2
          apt-get download -q "$pkg" > /dev/null; }; } ) || die "cannot download $pkg"
    deb="$(ls "$dir/debs/${pkg}_"*.deb | head -n1)"
  fi
  rm -rf "$dir/pkgs/$pkg"
  dpkg -x "$deb" "$dir/pkgs/$pkg" || die "cannot extract $deb"
  touch "$dir/pkgs/$pkg/.extracted"
}

have_gmsh() { /usr/bin/python3 -c 'import gmsh' > /dev/null 2>&1; }

count=0
while IFS=$'\t' read -r name pkg ver path sha licence copyright convert features points inci; do
  [[ "$name" == \#* || "$name" == name || -z "$name" ]] && continue
  [[ $ci -eq 1 && "$inci" != yes ]] && continue
  out="$dir/$name.stl"
  stamp="$sha $convert"
  # A gmsh STL is remade when the mesher script changes too.
  [[ "$convert" == gmsh ]] && stamp="$stamp $(sha256sum "$root/scripts/corpus_mesh.py" | cut -d" " -f1)"
  if [[ -f "$out" && -f "$out.stamp" && "$(cat "$out.stamp")" == "$stamp" ]]; then
    count=$((count + 1)); continue
  fi
  extract "$pkg" "$ver"
  src="$dir/pkgs/$pkg/$path"
  [[ -f "$src" ]] || die "$name: $path is not in $pkg"
  got="$(sha256sum "$src" | cut -d' ' -f1)"
  [[ "$got" == "$sha" ]] || die "$name: checksum mismatch for $pkg/$path: manifest $sha, file $got"
  tmp="$dir/$name.tmp.stl"  # gmsh picks the format from the extension
  case "$convert" in
    copy) cp "$src" "$tmp" ;;
    gunzip) gzip -dc "$src" > "$tmp" ;;
    gmsh)
      if ! have_gmsh; then
        [[ $EUID -eq 0 ]] || die "$name needs gmsh's python module: apt-get install python3-gmsh"
        apt-get install -y -q python3-gmsh > /dev/null || die "cannot install python3-gmsh"
      fi
      /usr/bin/python3 "$root/scripts/corpus_mesh.py" "$src" "$tmp" > /dev/null || die "$name: gmsh failed on $path" ;;
    *) die "$name: unknown conversion '$convert'" ;;
  esac
  mv "$tmp" "$out"
  echo "$stamp" > "$out.stamp"
  echo "corpus.sh: $name.stl from $pkg $path ($convert)"
  count=$((count + 1))
done < "$manifest"
echo "corpus.sh: $count parts in $dir"
