#!/usr/bin/env bash
# Builds a tiny consumer against an installed auger with find_package(auger) and runs it.
set -euo pipefail
prefix=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(consumer CXX)
find_package(auger REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE auger::estimator)
CMAKE
cat > "$work/main.cpp" <<'CPP'
#include <auger/estimator/table.hpp>
#include <iostream>
int main() {
  const auger::Table t = auger::parse_table_csv(
      "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n160,70,75,20,1,0.1\n160,70,75,70,3.5,0.35\n", "inline");
  const auto blob = auger::encode_augtab(t);
  auger::TableView view;
  if (view.open(blob.data(), blob.size()) != auger::Status::kOk) return 1;
  std::cout << "consumer: loaded a table of " << view.point_count() << " points\n";
  return 0;
}
CPP
cmake -S "$work" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
test -x "$prefix/bin/auger"
echo "install: binaries, headers and find_package(auger) work"
