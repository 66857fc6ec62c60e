# Sourced by the test scripts: `ensure_package PACKAGE REASON CHECK...` installs the
# Debian package PACKAGE when the command CHECK... fails (`command -v chromium`, say).
# The package lists are refreshed first (`apt-get update`), because a machine image's
# lists can be older than the mirror, and apt then asks for versions the mirror no longer
# serves. It prints one line saying what it installs and why; without root it runs
# apt-get through sudo when sudo is there, and otherwise stops with the command to run.
ensure_package() {
    local package=$1 reason=$2
    shift 2
    if "$@" >/dev/null 2>&1; then
        return 0
    fi
    echo "installing the Debian package $package ($reason)" >&2
    local sudo=
    if [ "$(id -u)" -ne 0 ]; then
        if ! command -v sudo >/dev/null 2>&1; then
            echo "error: $package is missing; install it with: apt-get update && apt-get install -y $package" >&2
            return 2
        fi
        sudo=sudo
    fi
    if ! $sudo apt-get update -qq >/dev/null; then
        echo "error: apt-get update failed; the package lists are needed to install $package" >&2
        return 2
    fi
    if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$package" >/dev/null; then
        echo "error: apt-get could not install $package; try: apt-get update && apt-get install -y $package" >&2
        return 2
    fi
    if ! "$@" >/dev/null 2>&1; then
        echo "error: $package was installed but \`$*\` still fails" >&2
        return 2
    fi
}
