#pragma once

// Internal to the SQLite experience store: a prepared statement that refuses to bind a
// non-finite number.

#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "sqlite_errors.h"
#include "sqlite_statement_cache.h"

namespace adaptive_bt
{
namespace sqlite_store
{
/// One prepared statement: prepared here and finalized on scope exit, or taken from a
/// StatementCache and reset on scope exit (so it never holds a transaction open).
class Statement
{
public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path), owned_(true)
  {
    const int rc = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
    if (rc != SQLITE_OK)
      throwSqlite(rc, "experience store " + path + ": cannot prepare '" + sql + "': " + sqlite3_errmsg(db));
  }
  Statement(StatementCache& cache, const std::string& sql)
      : db_(cache.db()), stmt_(cache.get(sql)), path_(cache.path()), owned_(false)
  {
  }
  ~Statement()
  {
    if (owned_)
      sqlite3_finalize(stmt_);
    else
      reset();
  }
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
  bool owned_;
};

}  // namespace sqlite_store
}  // namespace adaptive_bt
