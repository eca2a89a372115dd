#!/usr/bin/env bash
# firmware-size.sh ELF MAP [BUILD_DIR]: flash and RAM of the firmware API in a linked Cortex-M4
# image, from the linker map (what --gc-sections kept, input section by input section).
#
#   table    the .augtab blob (a generated C array): not counted against the budget
#   app      the example loop, the blank port and the start-up code: the application's
#   fw       libauger_fw.a: the C API
#   core     libauger_estimator_core.a: the estimator it wraps
#   runtime  libgcc (soft double), libm, libc, libstdc++: what the library pulls in
#
# The budget (targets: under 16 KB of flash, under 1 KB of RAM besides the table) applies to
# the API's own code, fw + core: flash = text, rodata and data initialisers; RAM = their .data
# and .bss plus the caller's auger_fw_t (the size of the image's symbol `conveyor`). The
# runtime routines it pulls in (soft double, memcpy, exp, newlib's errno) are shared with the
# rest of a controller's firmware; they are listed, and the total with them is printed.
# Limits: AUGER_FW_FLASH_LIMIT (16384) and AUGER_FW_RAM_LIMIT (1024) bytes; exits 1 at or above
# them, or when .init_array is not empty.
# With BUILD_DIR, also lists the largest stack frames (-fstack-usage .su files).
set -euo pipefail

elf=${1:?usage: firmware-size.sh ELF MAP [BUILD_DIR]}
map=${2:?usage: firmware-size.sh ELF MAP [BUILD_DIR]}
build=${3:-}
flash_limit=${AUGER_FW_FLASH_LIMIT:-16384}
ram_limit=${AUGER_FW_RAM_LIMIT:-1024}
nm=${NM:-arm-none-eabi-nm}

storage=$("$nm" -S "$elf" | awk '$4 == "conveyor" { print $2 }')
storage=$((16#${storage:-0}))

sed -n '/^Linker script and memory map/,$p' "$map" | awk -v storage="$storage" \
    -v flash_limit="$flash_limit" -v ram_limit="$ram_limit" '
function hex(s,    i, c, v) {
  v = 0; s = tolower(s); sub(/^0x/, "", s)
  for (i = 1; i <= length(s); ++i) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
  return v
}
function category(file) {
  if (file ~ /port_table/) return "table"
  if (file ~ /libauger_fw\.a\(/) return "fw"
  if (file ~ /libauger_estimator_core\.a\(/) return "core"
  if (file ~ /libgcc\.a|libm\.a|libc(_nano)?\.a|libstdc\+\+|libsupc\+\+|libnosys/) return "runtime"
  return "app"
}
function add(sz, file,    c) {
  if (out == "") return
  c = category(file)
  if (out == "flash" || out == "data") flash[c] += sz
  if (out == "ram" || out == "data") ram[c] += sz
  if (c == "runtime") { lib = file; sub(/.*\//, "", lib); rt[lib] += sz }
}
# Output sections start in column 0.
/^\.[A-Za-z_]/ {
  name = $1
  if (name == ".isr_vector" || name == ".text" || name == ".init_array" || name == ".ARM.exidx") out = "flash"
  else if (name == ".data") out = "data"
  else if (name == ".bss") out = "ram"
  else out = ""
  if (name == ".init_array" && NF >= 3 && hex($3) != 0) ctors = hex($3)
  pending = ""
  next
}
# Input sections: " .text.x  0xADDR 0xSIZE file", or the name alone and the rest on the next line.
/^ \.[^ ]+ +0x[0-9a-f]+ +0x[0-9a-f]+ / { add(hex($3), $4); pending = ""; next }
/^ \.[^ ]+$/ { pending = $1; next }
/^ +0x[0-9a-f]+ +0x[0-9a-f]+ [^ ]/ { if (pending != "") add(hex($2), $3); pending = ""; next }
/^ \*fill\* +0x[0-9a-f]+ +0x[0-9a-f]+/ { if (out != "") { if (out != "ram") flash["pad"] += hex($3); if (out != "flash") ram["pad"] += hex($3) }; next }
{ pending = "" }
END {
  printf "firmware size (Cortex-M4, bytes)      flash      RAM\n"
  n = split("fw core runtime app table pad", cats, " ")
  for (i = 1; i <= n; ++i) printf "  %-32s %8d %8d\n", cats[i], flash[cats[i]], ram[cats[i]]
  for (l in rt) printf "    runtime: %-23s %8d\n", l, rt[l]
  api_flash = flash["fw"] + flash["core"]
  api_ram = ram["fw"] + ram["core"] + storage
  printf "  auger_fw_t storage (caller RAM)           %8d\n", storage
  printf "API (fw + core):              flash %6d of %d, RAM %5d of %d (RAM incl. the storage)\n", \
         api_flash, flash_limit, api_ram, ram_limit
  printf "API with its runtime:         flash %6d, RAM %5d\n", api_flash + flash["runtime"], api_ram + ram["runtime"]
  printf "whole image without the table: flash %6d, RAM %5d (stack not included)\n", \
         flash["fw"] + flash["core"] + flash["runtime"] + flash["app"] + flash["pad"], \
         ram["fw"] + ram["core"] + ram["runtime"] + ram["app"] + ram["pad"]
  bad = 0
  if (ctors > 0) { print "FAIL: .init_array is not empty: static constructors need a C++ runtime"; bad = 1 }
  if (api_flash >= flash_limit) { print "FAIL: flash over the limit"; bad = 1 }
  if (api_ram >= ram_limit) { print "FAIL: RAM over the limit"; bad = 1 }
  exit bad
}'
status=$?

if [[ -n "$build" ]]; then
  # .su lines: "file:line:col:function<TAB>bytes<TAB>qualifier".
  frames=$(find "$build" -name '*.su' \( -path '*auger_fw.dir*' -o -path '*estimator_core*' \) -print0 |
    xargs -0 cat | sed -E 's/^[^:]*:[0-9]+:[0-9]+://')
  echo "largest stack frames (bytes, -fstack-usage):"
  printf '%s\n' "$frames" | awk -F'\t' '{ printf "  %6d  %s\n", $2, $1 }' | sort -rn | sed -n 1,6p
  # The deepest call chain of a monitor step: an extended model with inlet_limit predicts the
  # base model again from inside apply_effects.
  printf '%s\n' "$frames" | awk -F'\t' '
    $1 ~ /auger_fw_monitor_step/ { f["step"] = $2 }
    $1 ~ /Estimator::predict/ { f["predict"] = $2 }
    $1 ~ /apply_effects/ { f["effects"] = $2 }
    $1 ~ /base_predict/ { f["base"] = $2 }
    $1 ~ /interpolate\(/ { f["interp"] = $2 }
    END {
      total = f["step"] + 2 * f["predict"] + f["effects"] + f["base"] + f["interp"]
      printf "stack of a monitor step, worst chain (step + predict + apply_effects + base_predict + predict + interpolate): %d bytes\n", total
    }'
fi
exit $status
