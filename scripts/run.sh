#!/usr/bin/env bash
# The main job on the shipped defaults: installs what is needed, builds, and runs `auger demo`
# (predictions from tables/default.augtab for the paper's conveyor, the theoretical methods
# beside them, and the suggested speed), then replays the shipped plant sample and diagnoses it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
build/apps/auger demo

# The plant side: the shipped sample (a DBC, a plant file and a candump log of a conveyor
# through speed steps) replayed against the table, measured versus predicted, and the
# suggested speed.
if [ -f logger/sample/plant.toml ]; then
  echo
  rm -f build/sample-replay.sqlite*
  build/apps/auger replay logger/sample/conveyor.log --plant logger/sample/plant.toml \
    --db build/sample-replay.sqlite
  # What the model gets wrong on that record, the named cause and the extended model.
  echo
  build/apps/auger diagnose --table tables/default.augtab --measured build/sample-replay.sqlite \
    --json build/sample-diagnosis.json --report build/sample-diagnosis --extended build/sample-extended.augtab
  # The plant page for that database: measured against predicted in a browser.
  echo
  echo "The plant page for the replayed sample database: start the server (Ctrl-C stops it)"
  echo "  build/apps/auger serve --db build/sample-replay.sqlite --diagnosis build/sample-diagnosis.json --http 127.0.0.1:8080"
  echo "and open http://127.0.0.1:8080/ in a browser on this machine (another machine: ssh -L 8080:127.0.0.1:8080 this-host,"
  echo "then the same address there; or --http 0.0.0.0:8080 --token SECRET and open http://this-host:8080/?token=SECRET)."
fi
