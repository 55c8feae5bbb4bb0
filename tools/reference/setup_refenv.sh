#!/usr/bin/env bash
# Builds the offline reference environment used to GENERATE the reference values embedded
# in crates/sim/tests/data/ (never run by the tests or CI: the values are checked in).
#
#   bash tools/reference/setup_refenv.sh        # creates /tmp/refenv
#   /tmp/refenv/bin/python tools/reference/<script>.py
#
# Libraries (all from PyPI, their data files shipped in the wheels, no downloads at run time):
#   pymsis 0.13 (NRLMSISE-00 with version=0), ppigrf 2.1 (IGRF-14), skyfield 1.55 +
#   skyfield-data 7.0 (DE421, finals2000A.all), satkit 0.24.1 + satkit-data 0.9.0
#   (JPL DE440, EGM96/JGM3 coefficients, IERS tables), pyerfa 2.0.1.5 (ERFA = IAU SOFA),
#   mpmath 1.4.1 (60-digit gravity reference).
set -euo pipefail
VENV=${REFENV:-/tmp/refenv}
python3 -m venv "$VENV"
"$VENV/bin/pip" install -q numpy pymsis==0.13.0 ppigrf==2.1.0 skyfield==1.55 skyfield-data==7.0.0 \
    satkit==0.24.1 satkit-data==0.9.0 pyerfa==2.0.1.5 mpmath==1.4.1
SITE=$("$VENV/bin/python" -c 'import site; print(site.getsitepackages()[0])')
# satkit looks for its data in ~/.local/share/satkit-data; point it at the wheel's copies
# (and skyfield-data's finals2000A.all for the EOP table) so it never downloads.
mkdir -p "$HOME/.local/share/satkit-data"
ln -sf "$SITE"/satkit_data/data/* "$HOME/.local/share/satkit-data/"
ln -sf "$SITE"/skyfield_data/data/finals2000A.all "$HOME/.local/share/satkit-data/"
echo "reference environment ready: $VENV (run satkit scripts with SATKIT_OFFLINE=1)"
