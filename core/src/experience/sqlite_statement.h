#pragma once

// Internal to the SQLite experience store: a prepared statement that refuses to bind a
// non-finite number, and the error that marks "another connection holds the lock".

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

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

/// One prepared statement, finalized on scope exit.
class Statement
{
public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path)
  {
    const int rc = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
    if (rc != SQLITE_OK)
      throwSqlite(rc, "experience store " + path + ": cannot prepare '" + sql + "': " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, int64_t v)
  {
    check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  /// SQLite stores a NaN as NULL, which would silently turn a bad number into "no value":
  /// every number is validated before a transaction starts, and this is the last guard.
  Statement& bind(int i, double v)
  {
    if (!std::isfinite(v))
      throw ExperienceStoreError("experience store " + path_ + ": refusing to bind the non-finite value " +
                                 std::to_string(v) + " to parameter " + std::to_string(i) + " of '" +
                                 sqlite3_sql(stmt_) + "'");
    check(sqlite3_bind_double(stmt_, i, v));
    return *this;
  }
  /// SQL NULL for an absent value (only where the schema allows NULL).
  Statement& bind(int i, const std::optional<double>& v)
  {
    if (v)
      return bind(i, *v);
    check(sqlite3_bind_null(stmt_, i));
    return *this;
  }
  Statement& bind(int i, const std::string& v)
  {
    check(sqlite3_bind_text(stmt_, i, v.data(), int(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bindBlob(int i, const void* data, size_t size)
  {
    // A null pointer would bind SQL NULL; an empty vector is an empty blob.
    static const char kEmpty = 0;
    check(sqlite3_bind_blob(stmt_, i, size ? data : &kEmpty, int(size), SQLITE_TRANSIENT));
    return *this;
  }
  /// True while rows come; throws on an error (StoreBusy when another connection holds a lock).
  bool step()
  {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW)
      return true;
    if (rc == SQLITE_DONE)
      return false;
    throwSqlite(rc, "experience store " + path_ + ": " + sqlite3_errmsg(db_));
  }
  /// Steps to the end, then resets the statement and its bindings for the next row.
  void run()
  {
    while (step())
    {
    }
    reset();
  }
  void reset()
  {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  bool isNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  int64_t int64(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::string text(int col) const
  {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
  }
  std::vector<double> doubles(int col) const
  {
    const void* blob = sqlite3_column_blob(stmt_, col);
    const int bytes = sqlite3_column_bytes(stmt_, col);
    std::vector<double> v(size_t(bytes) / sizeof(double));
    if (!v.empty())
      std::memcpy(v.data(), blob, v.size() * sizeof(double));
    return v;
  }

private:
  void check(int rc)
  {
    if (rc != SQLITE_OK)
      throw ExperienceStoreError("experience store " + path_ + ": cannot bind a value: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& path_;
};

}  // namespace sqlite_store
}  // namespace adaptive_bt
