#pragma once

// Internal to the SQLite experience store: statements prepared once per connection. Preparing
// an INSERT into a table with triggers and CHECKs costs more than running it, and the commit
// path runs the same few statements for every attempt.

#include <sqlite3.h>

#include <map>
#include <string>

#include "sqlite_errors.h"

namespace adaptive_bt
{
namespace sqlite_store
{
class StatementCache
{
public:
  StatementCache(sqlite3* db, const std::string& path) : db_(db), path_(path) {}
  ~StatementCache()
  {
    for (auto& [sql, stmt] : statements_)
      sqlite3_finalize(stmt);
  }
  StatementCache(const StatementCache&) = delete;
  StatementCache& operator=(const StatementCache&) = delete;

  /// The statement for `sql`, prepared on first use (sqlite3_prepare_v2 prepares it again by
  /// itself after a schema change, e.g. a migration by another process).
  sqlite3_stmt* get(const std::string& sql)
  {
    auto it = statements_.find(sql);
    if (it != statements_.end())
      return it->second;
    sqlite3_stmt* stmt = nullptr;
    const int rc = sqlite3_prepare_v2(db_, sql.c_str(), int(sql.size()), &stmt, nullptr);
    if (rc != SQLITE_OK)
      throwSqlite(rc, "experience store " + path_ + ": cannot prepare '" + sql + "': " + sqlite3_errmsg(db_));
    statements_.emplace(sql, stmt);
    return stmt;
  }
  sqlite3* db() const { return db_; }
  const std::string& path() const { return path_; }

private:
  sqlite3* db_;
  const std::string& path_;
  std::map<std::string, sqlite3_stmt*> statements_;
};

}  // namespace sqlite_store
}  // namespace adaptive_bt
