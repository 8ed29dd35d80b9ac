#pragma once

// Internal to the SQLite experience store: the error that marks "another connection holds the
// lock", and turning SQLite result codes into errors.

#include <sqlite3.h>

#include <string>

#include "adaptive_bt/experience/experience_store.h"

namespace adaptive_bt
{
namespace sqlite_store
{
/// SQLite reported SQLITE_BUSY or SQLITE_LOCKED: another connection holds a lock this one
/// needs. The store retries the whole transaction; callers outside never see this type.
class StoreBusy : public ExperienceStoreError
{
public:
  using ExperienceStoreError::ExperienceStoreError;
};

inline bool isBusy(int rc)
{
  const int primary = rc & 0xff;  // extended result codes are on
  return primary == SQLITE_BUSY || primary == SQLITE_LOCKED;
}

/// Throws StoreBusy for a busy result code, ExperienceStoreError for any other.
[[noreturn]] inline void throwSqlite(int rc, const std::string& message)
{
  if (isBusy(rc))
    throw StoreBusy(message);
  throw ExperienceStoreError(message);
}

/// Runs `sql` (one or more statements, no results) on `db`.
inline void execSql(sqlite3* db, const std::string& path, const char* sql)
{
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err);
  if (rc != SQLITE_OK)
  {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throwSqlite(rc, "experience store " + path + ": " + msg);
  }
}

}  // namespace sqlite_store
}  // namespace adaptive_bt
