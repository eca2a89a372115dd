#!/usr/bin/env bash
# The plant page as a person sees it: headless Chromium opens the page that `auger serve`
# serves from the replayed sample database, the test reads from the page's DOM the plotted
# series and their point counts, the suggested speed and the latest event, compares them with
# the database, and takes a screenshot. Then the same during a replay that is still running.
# Usage: plant_page.sh AUGER SOURCE_DIR OUT_DIR      Exit 77 (ctest: skipped) without Chromium.
set -euo pipefail
auger=$1
src=$2
out=$3

chrome=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
if [ -z "$chrome" ]; then
  echo "SKIPPED: no chromium on this machine (scripts/install-deps.sh installs Debian's chromium)"
  exit 77
fi
command -v sqlite3 >/dev/null || { echo "SKIPPED: no sqlite3 command"; exit 77; }

rm -rf "$out"
mkdir -p "$out"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

browse() {  # browse URL WHAT [extra chromium flags...]: runs the page's script, then WHAT
  local url=$1 what=$2
  shift 2
  timeout 60 "$chrome" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run \
    --no-default-browser-check --disable-extensions --disable-background-networking \
    --user-data-dir="$out/profile" --window-size=1280,1400 --hide-scrollbars \
    --virtual-time-budget=10000 "$@" "$what" "$url" 2>>"$out/chromium.log"
}

serve() {  # serve DB LOG [flags]: starts auger serve on a free port; sets $url
  local db=$1 log=$2
  shift 2
  "$auger" serve --db "$db" --http 127.0.0.1:0 "$@" >"$log" 2>&1 &
  pids+=($!)
  url=""
  for _ in $(seq 100); do
    url=$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$log" | head -n 1 || true)
    [ -n "$url" ] && return 0
    sleep 0.1
  done
  cat "$log"
  fail "auger serve printed no URL"
}

attr() {  # attr FILE SERIES: the data-points of that series' path
  grep -o "data-series=\"$2\" data-points=\"[0-9]*\"" "$1" | head -n 1 | grep -o '[0-9]*"$' | tr -d '"'
}

# 1. A replayed sample database, its diagnosis, and the page over it.
db=$out/replay.sqlite
"$auger" replay "$src/logger/sample/conveyor.log" --plant "$src/logger/sample/plant.toml" --db "$db" --quiet \
  >"$out/replay.txt"
diag=()
if "$auger" diagnose --table "$src/tables/default.augtab" --measured "$db" --json "$out/diagnosis.json" \
  >"$out/diagnose.txt" 2>&1; then
  diag=(--diagnosis "$out/diagnosis.json")
fi
serve "$db" "$out/serve.txt" "${diag[@]}"
echo "page: $url"
browse "${url}?stream=0" --dump-dom >"$out/page.html" || fail "the browser did not finish"
grep -q 'data-ready="1"' "$out/page.html" || fail "the page did not finish drawing (data-ready)"

samples=$(sqlite3 "$db" "SELECT COUNT(*) FROM samples")
echo "database: $samples samples, $(sqlite3 "$db" "SELECT COUNT(*) FROM events") events"
for s in Q_tph Q_pred_tph P_kW P_pred_kW n_rpm n_suggested_rpm; do
  n=$(attr "$out/page.html" "$s")
  [ -n "$n" ] || fail "series $s is not plotted"
  echo "plotted $s: $n points"
  [ "$n" -gt 0 ] || fail "series $s has no points"
  [ "$n" -le "$samples" ] || fail "series $s has more points ($n) than samples ($samples)"
done
grep -q 'class="band"[^>]*data-band="Q_band_tph"' "$out/page.html" || fail "no residual band on the flow plot"

want_n=$(sqlite3 "$db" "SELECT n_suggested_rpm FROM samples WHERE n_suggested_rpm IS NOT NULL ORDER BY rowid DESC LIMIT 1")
got_n=$(grep -o 'id="suggested-speed" data-value="[^"]*"' "$out/page.html" | sed 's/.*data-value="//; s/"$//')
echo "suggested speed: page $got_n rpm, database $want_n rpm"
awk -v a="$got_n" -v b="$want_n" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d < 1e-6) }' ||
  fail "suggested speed on the page ($got_n) is not the database's ($want_n)"

want_kind=$(sqlite3 "$db" "SELECT kind FROM events ORDER BY rowid DESC LIMIT 1")
got_kind=$(grep -o 'id="latest-event" data-kind="[^"]*"' "$out/page.html" | sed 's/.*data-kind="//; s/"$//')
echo "latest event: page '$got_kind', database '$want_kind'"
[ "$got_kind" = "$want_kind" ] || fail "latest event on the page is not the database's"
if [ ${#diag[@]} -gt 0 ]; then
  cause=$(grep -o '<b id="diagnosis-cause">[^<]*' "$out/page.html" | sed 's/.*>//')
  echo "diagnosis cause on the page: $cause"
  [ -n "$cause" ] || fail "the diagnosis is not shown"
fi

browse "${url}?stream=0" --screenshot="$out/plant-page.png" >/dev/null
[ -s "$out/plant-page.png" ] || fail "no screenshot"
echo "screenshot: $out/plant-page.png ($(stat -c %s "$out/plant-page.png") bytes)"

# 2. During a replay: the logger writes while the page is open, following the live stream (the
# page closes the stream after 3 sample messages so that the headless browser's clock goes on).
live=$out/live.sqlite
"$auger" replay "$src/logger/sample/conveyor.log" --plant "$src/logger/sample/plant.toml" --db "$live" \
  --realtime --rate 4 --quiet >"$out/live-replay.txt" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  [ -f "$live" ] && [ "$(sqlite3 "$live" "SELECT COUNT(*) FROM samples" 2>/dev/null || echo 0)" -gt 20 ] && break
  sleep 0.1
done
serve "$live" "$out/serve-live.txt"
browse "${url}?last=60&stream_close_after=3" --dump-dom >"$out/page-live.html" || fail "the browser did not finish (stream)"
n=$(attr "$out/page-live.html" Q_tph)
got=$(grep -o 'data-stream-samples="[0-9]*"' "$out/page-live.html" | grep -o '[0-9]*' || true)
echo "during the replay: Q_tph plotted with ${n:-no} points; live sample messages received: ${got:-none};" \
  "$(grep -o 'id="stream-state"[^>]*>[^<]*' "$out/page-live.html" | sed 's/.*>//')"
[ -n "$n" ] && [ "$n" -gt 0 ] || fail "the page shows nothing during a replay"
[ -n "$got" ] && [ "$got" -ge 3 ] || fail "the page got no live samples from the stream"
browse "${url}?last=60&stream_close_after=3" --screenshot="$out/plant-page-live.png" >/dev/null || true
echo "PASS"
