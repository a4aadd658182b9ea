#!/usr/bin/env bash
# The main job on embedded defaults: installs what is missing, builds, and runs `cavern replay`
# (shipped cave4 display, default scene, default head track); output in ./replay_out.
# Extra arguments go to `cavern replay` (see build/release/cli/cavern replay --help).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
source "$here/scripts/stages.sh"
stage "install dependencies" bash "$here/scripts/install-deps.sh"
stage "build" bash "$here/scripts/build.sh" release
stage "cavern replay" "$here/build/release/cli/cavern" replay "$@"
stage_summary
