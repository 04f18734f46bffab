#!/usr/bin/env bash
# prepare-headers.sh -- fetch the Debian *source* package matching the installed
# OpenFOAM binaries (libopenfoam) and lay out wmake-style lnInclude directories,
# so that solvers can be compiled against Debian's /usr/lib/lib*.so.
#
#   tools/openfoam/prepare-headers.sh [--print-dir] [--force]
#
# Cache dir: ${DEM_OPENFOAM_CACHE:-/var/cache/demfoam/openfoam-<source version>}
#   <cache>/OpenFOAM/src/...          patched upstream src/ tree (Debian patches applied)
#   <cache>/OpenFOAM/src/*/lnInclude  flat symlink dirs (like wmakeLnInclude)
#   <cache>/include-dirs.txt          include dirs for a finiteVolume incompressible solver
#   <cache>/.prepared                 stamp (content: source version); present == complete
# System apt state is never touched: a private Dir::State / Dir::Cache /
# Dir::Etc::SourceParts under <cache>/.apt is used and deleted afterwards.
# On failure: exits non-zero with one line "prepare-headers: FAILED: <reason>" on stderr.
set -euo pipefail

die() { echo "prepare-headers: FAILED: $*" >&2; exit 1; }
# first apt error line of a log (E:, then W:, then Err:)
aptwhy() { { grep -m1 '^E:' "$1" || grep -m1 '^W:' "$1" || grep -m1 '^Err' "$1" || tail -1 "$1"; } 2>/dev/null | cut -c1-300; }
log() { [ "${QUIET:-0}" = 1 ] || echo "prepare-headers: $*" >&2; }

PRINT_DIR=0; FORCE=0
for a in "$@"; do
  case "$a" in
    --print-dir) PRINT_DIR=1; QUIET=1 ;;
    --force) FORCE=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) die "unknown argument '$a'" ;;
  esac
done

command -v dpkg-query >/dev/null || die "dpkg-query not found (not a Debian system?)"

# --- installed binary version -> source version ------------------------------
# libopenfoam may be a binNMU (e.g. 1912.200626-1+b1); its source version
# (${source:Version}, e.g. 1912.200626-1) is what 'apt-get source' provides.
BIN_STATUS=$(dpkg-query -W -f='${db:Status-Abbrev}' libopenfoam 2>/dev/null || true)
case "$BIN_STATUS" in ii*) ;; *) die "package libopenfoam is not installed (apt-get install openfoam libopenfoam)";; esac
BIN_VER=$(dpkg-query -W -f='${Version}' libopenfoam)
SRC_PKG=$(dpkg-query -W -f='${source:Package}' libopenfoam)
SRC_VER=$(dpkg-query -W -f='${source:Version}' libopenfoam)
{ [ -n "$SRC_PKG" ] && [ -n "$SRC_VER" ]; } || die "cannot determine source package of libopenfoam"
# openfoam (binaries) must come from the very same source build
OF_STATUS=$(dpkg-query -W -f='${db:Status-Abbrev}' openfoam 2>/dev/null || true)
case "$OF_STATUS" in
  ii*) OF_SRC_VER=$(dpkg-query -W -f='${source:Version}' openfoam)
       [ "$OF_SRC_VER" = "$SRC_VER" ] || die "openfoam (source $OF_SRC_VER) and libopenfoam (source $SRC_VER) come from different source versions";;
esac

CACHE=${DEM_OPENFOAM_CACHE:-/var/cache/demfoam/openfoam-$SRC_VER}
STAMP="$CACHE/.prepared"

if [ "$FORCE" = 0 ] && [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$SRC_VER" ]; then
  log "up to date: $CACHE ($SRC_PKG $SRC_VER, binary $BIN_VER)"
  [ "$PRINT_DIR" = 1 ] && echo "$CACHE"
  exit 0
fi
if [ -f "$STAMP" ] && [ "$FORCE" = 0 ]; then
  die "cache $CACHE has stamp for '$(cat "$STAMP")' but installed source version is $SRC_VER (use --force or another DEM_OPENFOAM_CACHE)"
fi

for t in apt-get dpkg-source find ln; do
  command -v "$t" >/dev/null || die "'$t' not found (apt-get install dpkg-dev)"
done

mkdir -p "$CACHE" 2>/dev/null || die "cannot create cache dir $CACHE (set DEM_OPENFOAM_CACHE to a writable dir)"
[ -w "$CACHE" ] || die "cache dir $CACHE is not writable (set DEM_OPENFOAM_CACHE to a writable dir)"
exec 9>"$CACHE/.lock"
if command -v flock >/dev/null; then flock 9 || die "cannot lock $CACHE/.lock"; fi
# Another process may have finished while we waited for the lock.
if [ "$FORCE" = 0 ] && [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$SRC_VER" ]; then
  [ "$PRINT_DIR" = 1 ] && echo "$CACHE"; exit 0
fi
rm -f "$STAMP"
T0=$(date +%s)

# --- private apt configuration ------------------------------------------------
APT="$CACHE/.apt"
rm -rf "$APT" "$CACHE/download" "$CACHE/OpenFOAM" "$CACHE/include-dirs.txt"
mkdir -p "$APT/etc/sources.list.d" "$APT/etc/preferences.d" "$APT/etc/apt.conf.d" \
         "$APT/state/lists/partial" "$APT/cache/archives/partial" "$CACHE/download"
SRCS="$APT/etc/sources.list.d/deb-src.sources"
: > "$SRCS"
shopt -s nullglob
for f in /etc/apt/sources.list.d/*.sources; do
  # deb822: "Types: deb" -> "Types: deb-src" (keeps URIs/Suites/Signed-By as configured)
  sed -E 's/^([Tt]ypes:[[:space:]]*)(.*)$/\1deb-src/' "$f" >> "$SRCS"; echo >> "$SRCS"
done
LEGACY="$APT/etc/sources.list.d/deb-src.list"
: > "$LEGACY"
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$f" ] || continue
  sed -nE 's/^[[:space:]]*deb([[:space:]]+)/deb-src\1/p' "$f" >> "$LEGACY"
done
shopt -u nullglob
grep -qi '^types:' "$SRCS" || [ -s "$LEGACY" ] || die "no apt sources found in /etc/apt to derive deb-src entries from"

APTOPTS=(
  -o "Dir::State=$APT/state"
  -o "Dir::State::Lists=$APT/state/lists"
  -o "Dir::State::status=/var/lib/dpkg/status"
  -o "Dir::Cache=$APT/cache"
  -o "Dir::Cache::Archives=$APT/cache/archives"
  -o "Dir::Cache::pkgcache="
  -o "Dir::Cache::srcpkgcache="
  -o "Dir::Etc::SourceList=/dev/null"
  -o "Dir::Etc::SourceParts=$APT/etc/sources.list.d"
  -o "Dir::Etc::Preferences=/dev/null"
  -o "Dir::Etc::PreferencesParts=$APT/etc/preferences.d"
  -o "Debug::NoLocking=1"
  -o "APT::Sandbox::User=root"
  -o "Acquire::Languages=none"
)
log "apt-get update (private state in $APT)"
apt-get "${APTOPTS[@]}" -q update > "$APT/update.log" 2>&1 \
  || die "private 'apt-get update' for deb-src failed: $(aptwhy "$APT/update.log")"
ls "$APT/state/lists/"*_Sources* >/dev/null 2>&1 \
  || die "no deb-src index downloaded: $(aptwhy "$APT/update.log")"

log "apt-get source --download-only $SRC_PKG=$SRC_VER"
( cd "$CACHE/download" && apt-get "${APTOPTS[@]}" -q source --download-only "$SRC_PKG=$SRC_VER" ) > "$APT/source.log" 2>&1 \
  || die "'apt-get source $SRC_PKG=$SRC_VER' failed: $(aptwhy "$APT/source.log")"

UPSTREAM=${SRC_VER#*:}; UPSTREAM_NOREV=${UPSTREAM%-*}
DSC="$CACHE/download/${SRC_PKG}_${UPSTREAM}.dsc"
[ -f "$DSC" ] || die "expected $DSC after apt-get source, not found"
DSC_VER=$(sed -n 's/^Version:[[:space:]]*//p' "$DSC" | head -1)
[ "$DSC_VER" = "$SRC_VER" ] || die "source package version '$DSC_VER' != installed source version '$SRC_VER' (binary $BIN_VER)"

log "dpkg-source -x (applying Debian patches)"
rm -rf "$CACHE/OpenFOAM.tmp"
dpkg-source --no-copy -x "$DSC" "$CACHE/OpenFOAM.tmp" > "$APT/dpkg-source.log" 2>&1 \
  || die "dpkg-source -x $DSC failed: $(tail -1 "$APT/dpkg-source.log")"
grep -q 'applying' "$APT/dpkg-source.log" || log "note: no Debian patches were applied"

SRC="$CACHE/OpenFOAM.tmp/src"
[ -f "$SRC/OpenFOAM/include/fvCFD.H" ] || [ -f "$SRC/finiteVolume/cfdTools/general/include/fvCFD.H" ] \
  || die "extracted tree lacks src/finiteVolume/cfdTools/general/include/fvCFD.H"
# OpenFOAM's own API number must match the binaries' (OPENFOAM=1912 for v1912)
API=$(sed -n 's/^api=//p' "$CACHE/OpenFOAM.tmp/META-INFO/api-info" 2>/dev/null || true)
[ -n "$API" ] || API=$(sed -n 's/^WM_VERSION *= *OPENFOAM=//p' "$CACHE/OpenFOAM.tmp/wmake/rules/General/general" | head -1)
[ "$API" = "${UPSTREAM_NOREV%%.*}" ] || die "OpenFOAM API '$API' of source does not match version $UPSTREAM_NOREV"

# --- lnInclude: same rules as wmake/wmakeLnInclude (first basename wins) ------
# done for every library directory (one with a Make/ subdir) under src/
log "creating lnInclude directories"
NLIB=0
while IFS= read -r -d '' make; do
  lib=${make%/Make}
  mkdir -p "$lib/lnInclude"
  ( cd "$lib/lnInclude" &&
    find .. \( -name lnInclude -o -name Make -o -name config -o -name noLink \) -prune \
         -o \( -name '*.[CHch]' -o -name '*.cc' -o -name '*.hh' -o -name '*.[ch]xx' \
               -o -name '*.[ch]pp' -o -name '*.type' \) -print0 \
    | awk 'BEGIN{RS="\0"; ORS="\0"} { n=$0; sub(/.*\//,"",n); if (!(n in seen)) { seen[n]=1; print } }' \
    | xargs -0 -r ln -s -t . ) || die "creating $lib/lnInclude failed"
  NLIB=$((NLIB+1))
done < <(find "$SRC" -type d -name Make -not -path '*/lnInclude/*' -print0)
[ "$NLIB" -gt 50 ] || die "only $NLIB library dirs found under src/ (unexpected source layout)"
[ -e "$SRC/OpenFOAM/lnInclude/fvCFD.H" ] || [ -e "$SRC/finiteVolume/lnInclude/fvCFD.H" ] \
  || die "fvCFD.H not reachable from lnInclude after linking"

# --- trim: tutorials and docs are not needed for compiling -------------------
rm -rf "$CACHE/OpenFOAM.tmp/tutorials" "$CACHE/OpenFOAM.tmp/doc"
( cd "$CACHE/download" && sha256sum -- * > "$CACHE/source-files.sha256" )
cp "$DSC" "$CACHE/"
rm -rf "$CACHE/download" "$APT"
mv "$CACHE/OpenFOAM.tmp" "$CACHE/OpenFOAM"

# include dirs for a finiteVolume (incompressible, pimpleFoam-like) solver, order as wmake
S="$CACHE/OpenFOAM/src"
cat > "$CACHE/include-dirs.txt" <<EOL
$S/finiteVolume/lnInclude
$S/meshTools/lnInclude
$S/sampling/lnInclude
$S/TurbulenceModels/turbulenceModels/lnInclude
$S/TurbulenceModels/incompressible/lnInclude
$S/transportModels
$S/transportModels/incompressible/singlePhaseTransportModel
$S/dynamicMesh/lnInclude
$S/dynamicFvMesh/lnInclude
$S/OpenFOAM/lnInclude
$S/OSspecific/POSIX/lnInclude
EOL
while read -r d; do [ -d "$d" ] || die "include dir $d missing"; done < "$CACHE/include-dirs.txt"

cat > "$CACHE/openfoam.env" <<EOL
# generated by prepare-headers.sh -- source me (POSIX sh)
DEM_OPENFOAM_VERSION='$SRC_VER'
DEM_OPENFOAM_BINARY_VERSION='$BIN_VER'
DEM_OPENFOAM_API='$API'
DEM_OPENFOAM_SRC='$S'
DEM_OPENFOAM_CXXFLAGS='-std=c++17 -m64 -pthread -fPIC -DOPENFOAM=$API -DWM_DP -DWM_LABEL_SIZE=32 -DNoRepository -ftemplate-depth-100'
DEM_OPENFOAM_LIBDIR='/usr/lib'
EOL

echo "$SRC_VER" > "$STAMP"
log "done in $(( $(date +%s) - T0 ))s: $CACHE ($(du -sh "$CACHE" | cut -f1)), $NLIB lnInclude dirs"
[ "$PRINT_DIR" = 1 ] && echo "$CACHE"
exit 0
