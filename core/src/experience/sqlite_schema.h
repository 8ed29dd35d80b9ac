#pragma once

// Internal to the SQLite experience store: the schema of version 2 and the migration from
// version 1. Both run inside the caller's write transaction (BEGIN IMMEDIATE), so a crash or
// an error leaves the file exactly as it was.

#include <string>

struct sqlite3;

namespace adaptive_bt
{
namespace sqlite_store
{
/// Creates every table, index and trigger of version 2 in an empty database and sets
/// `PRAGMA user_version`.
void createSchema(sqlite3* db, const std::string& path);

/// Rebuilds a version-1 store as version 2, keeping every row and id. Requires
/// `PRAGMA foreign_keys=OFF` (tables referenced by foreign keys are dropped and rebuilt).
void migrateFromVersion1(sqlite3* db, const std::string& path);

}  // namespace sqlite_store
}  // namespace adaptive_bt
