#!/usr/bin/env bash
# CI's check that `ensure_package` works on a machine whose package lists are missing or
# stale: the lists are removed, then a small package that is not installed (sl, which
# puts /usr/games/sl on the machine) is installed through it. Without the refresh,
# apt-get cannot locate the package and this check fails. The package is removed again
# at the end. Needs root (CI runs as root); it changes the machine's package state, so
# the README's test command does not run it.
set -euo pipefail
cd "$(dirname "$0")/.."
. tools/ensure-package.sh
package=sl
probe=/usr/games/sl
if [ "$(id -u)" -ne 0 ]; then
    echo "check-ensure-package: needs root, skipped" >&2
    exit 0
fi
if dpkg -s "$package" >/dev/null 2>&1; then
    DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq "$package" >/dev/null
fi
rm -rf /var/lib/apt/lists/*
if ! ensure_package "$package" "the check of the installer's refresh" test -x "$probe"; then
    echo "check-ensure-package: FAILED: $package could not be installed with the package lists removed" >&2
    exit 1
fi
DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq "$package" >/dev/null
echo "check-ensure-package: $package installed with the package lists removed first" >&2
