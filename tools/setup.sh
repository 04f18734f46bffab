# Shared by Allrun and Alltest: install missing Debian packages, configure and build.
# Sourced, not executed. Quick when nothing changed.

DEM_ROOT=${DEM_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}

# what building and running needs
DEM_BUILD_PACKAGES=(cmake g++ make libeigen3-dev libyaml-cpp-dev libhdf5-dev libcli11-dev
                    libgtest-dev libbenchmark-dev python3-matplotlib python3-h5py python3-numpy)
# what the full test suite needs on top (ParaView opens our XDMF headless under Xvfb)
DEM_TEST_PACKAGES=(hdf5-tools paraview python3-paraview xvfb xauth)
# the coupled solver: Debian's OpenFOAM v1912 (libraries, tools, tutorials) and Open MPI;
# dpkg-dev unpacks OpenFOAM's source package for its headers (tools/openfoam/)
DEM_OPENFOAM_PACKAGES=(openfoam libopenfoam openfoam-examples openmpi-bin dpkg-dev)

# Prepares OpenFOAM's headers (cached; instant once done). Without them demFoam is not built
# and every coupled test would be lost, so a failure returns 1 with the reason on stderr; with
# DEM_ALLOW_MISSING=1 (./Alltest --allow-missing) it says so and returns 0, and the coupled
# tests then skip with the same reason. Callers that need no demFoam (Allrun) may go on.
dem_prepare_openfoam() {
    local why
    if ! why=$(bash "$DEM_ROOT/tools/openfoam/prepare-headers.sh" 2>&1 >/dev/null); then
        echo "OpenFOAM headers not prepared; demFoam will not be built: ${why##*FAILED: }" >&2
        # a configured tree keeps its verdict; configure again once they can be prepared
        if [ "${DEM_ALLOW_MISSING:-}" = 1 ]; then
            echo "DEM_ALLOW_MISSING=1: going on; the coupled tests will be skipped" >&2
            return 0
        fi
        return 1
    fi
}

dem_ensure_packages() {
    local missing=() p
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "Installing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -q >/dev/null
    $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
}

# dem_build DIR [cmake options...]
dem_build() {
    local dir=$1
    shift
    if [ ! -f "$dir/CMakeCache.txt" ]; then
        cmake -S "$DEM_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DDEM_WERROR=ON "$@" >"$DEM_ROOT/.cmake-configure.log" 2>&1 ||
            { cat "$DEM_ROOT/.cmake-configure.log"; return 1; }
    fi
    mkdir -p "$dir"
    if ! cmake --build "$dir" -j"$(nproc)" >"$dir/build.log" 2>&1; then
        grep -E "error|Error" -A5 "$dir/build.log" | head -80
        echo "Build failed; full log: $dir/build.log"
        return 1
    fi
}
