#pragma once
/// Read-only opening of an SQLite database, shared by the logger's store and the diagnosis's
/// reader of it (header-only: the diagnosis target does not link the logger).
#include <sqlite3.h>

#include <cstdio>
#include <string>

namespace auger::logger {

/// Opens a database read-only. A WAL database on read-only media (no -shm file, and no right to
/// make one) cannot be read through the normal read-only open ("attempt to write a readonly
/// database"): then it is opened again as immutable (file:PATH?immutable=1), which reads the
/// main file as it is. Returns an SQLite code; *db is set either way (close it).
inline int open_sqlite_read_only(const std::string& path, sqlite3** db) {
  int rc = sqlite3_open_v2(path.c_str(), db, SQLITE_OPEN_READONLY, nullptr);
  if (rc == SQLITE_OK) rc = sqlite3_exec(*db, "PRAGMA schema_version", nullptr, nullptr, nullptr);
  const int primary = rc & 0xFF;
  if (rc == SQLITE_OK || (primary != SQLITE_READONLY && primary != SQLITE_CANTOPEN && primary != SQLITE_IOERR &&
                          primary != SQLITE_BUSY))
    return rc;
  sqlite3_close(*db);
  *db = nullptr;
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '?' || c == '#' || c == '%') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  uri += "?immutable=1";
  return sqlite3_open_v2(uri.c_str(), db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
}

}  // namespace auger::logger
