#include "sqlite_schema.h"

#include <sqlite3.h>

#include "sqlite_statement.h"

namespace adaptive_bt
{
namespace sqlite_store
{
namespace
{
// Tables that version 2 has exactly as version 1 had them.
const char* const kTablesOfBothVersions = R"SQL(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE tasks(task TEXT PRIMARY KEY, state_bin_width REAL NOT NULL, joint_names TEXT NOT NULL);
CREATE TABLE trials(id INTEGER PRIMARY KEY, run TEXT NOT NULL, task TEXT NOT NULL, ablation TEXT NOT NULL,
                    device_instance TEXT NOT NULL, seed INTEGER NOT NULL, trial_index INTEGER NOT NULL,
                    started_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));
CREATE TABLE trial_results(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), success INTEGER NOT NULL,
                           reason TEXT NOT NULL, counted_attempts INTEGER NOT NULL, duration_s REAL NOT NULL);
CREATE TABLE state_offsets(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), offset REAL NOT NULL);
CREATE TABLE attempt_accounting(attempt_id INTEGER PRIMARY KEY REFERENCES attempts(id), counted INTEGER NOT NULL);
CREATE TABLE effort_bins(attempt_id INTEGER NOT NULL, bin INTEGER NOT NULL, samples INTEGER NOT NULL,
                         max_abs_effort BLOB NOT NULL, PRIMARY KEY(attempt_id, bin)) WITHOUT ROWID;
)SQL";

// The columns of version 2's attempts. A state is NULL exactly when state_known = 0, and a
// known state is finite: in SQLite 9e999 reads as +Inf, so `abs(x) < 9e999` holds exactly for
// finite x. The IS NOT NULL beside it matters: a CHECK whose value is NULL passes.
const char* const kAttemptsColumns = R"SQL((
  id INTEGER PRIMARY KEY, trial_id INTEGER NOT NULL REFERENCES trials(id),
  attempt_index INTEGER NOT NULL, task TEXT NOT NULL, strategy TEXT NOT NULL,
  parameter REAL NOT NULL, params TEXT NOT NULL,
  start_state REAL, end_state REAL, state_known INTEGER NOT NULL CHECK(state_known IN (0, 1)),
  outcome TEXT NOT NULL, ended_by TEXT NOT NULL, reason TEXT NOT NULL, cause TEXT NOT NULL,
  started_at_s REAL NOT NULL, duration_s REAL NOT NULL, sample_count INTEGER NOT NULL,
  CHECK((state_known = 1 AND start_state IS NOT NULL AND end_state IS NOT NULL AND abs(start_state) < 9e999 AND
         abs(end_state) < 9e999) OR
        (state_known = 0 AND start_state IS NULL AND end_state IS NULL))))SQL";

// The columns of version 2's samples. Each row carries its attempt's state_known, so that the
// rule "NULL exactly when unknown" is a CHECK of the row itself: a trigger that looked the
// attempt up runs a sub-program for every sample (37 % more instructions to record an attempt).
// The flag costs no payload byte (SQLite stores the integers 0 and 1 in the row header);
// that it equals the attempt's is what the store writes and `experience check` verifies.
const char* const kSamplesColumns = R"SQL((
  attempt_id INTEGER NOT NULL, seq INTEGER NOT NULL, t_s REAL NOT NULL,
  state REAL, state_known INTEGER NOT NULL, effort BLOB NOT NULL,
  CHECK((state_known = 1 AND state IS NOT NULL AND abs(state) < 9e999) OR (state_known = 0 AND state IS NULL)),
  PRIMARY KEY(attempt_id, seq)) WITHOUT ROWID)SQL";

const char* const kIndexesAndTriggers = R"SQL(
CREATE INDEX attempts_by_task_strategy ON attempts(task, strategy, trial_id);
CREATE INDEX attempts_by_trial ON attempts(trial_id, attempt_index);
CREATE TRIGGER attempts_state_known_is_fixed BEFORE UPDATE OF state_known ON attempts
WHEN NEW.state_known IS NOT OLD.state_known
BEGIN
  SELECT RAISE(ABORT, 'attempts: state_known of a recorded attempt never changes (its samples and bins depend on it)');
END;
CREATE TRIGGER samples_state_known_is_fixed BEFORE UPDATE OF attempt_id, state_known ON samples
WHEN NEW.attempt_id IS NOT OLD.attempt_id OR NEW.state_known IS NOT OLD.state_known
BEGIN
  SELECT RAISE(ABORT, 'samples: a sample''s attempt and state_known never change');
END;
CREATE TRIGGER effort_bins_of_known_states BEFORE INSERT ON effort_bins
WHEN NOT EXISTS(SELECT 1 FROM attempts a WHERE a.id = NEW.attempt_id AND a.state_known = 1)
BEGIN
  SELECT RAISE(ABORT, 'effort_bins: bins are of attempts whose state is known (state_known = 1)');
END;
)SQL";

// Version 1 had no way to say "unknown": an estimator's infinite value went in as a number
// (a NaN could not: SQLite made it NULL and NOT NULL refused it). Such an attempt, or one with
// any infinite sample state, becomes an attempt of unknown state; nothing else changes.
const char* const kCopyVersion1Rows = R"SQL(
INSERT INTO attempts_v2(id, trial_id, attempt_index, task, strategy, parameter, params, start_state, end_state,
                        state_known, outcome, ended_by, reason, cause, started_at_s, duration_s, sample_count)
SELECT id, trial_id, attempt_index, task, strategy, parameter, params,
       CASE WHEN known THEN start_state END, CASE WHEN known THEN end_state END, known,
       outcome, ended_by, reason, cause, started_at_s, duration_s, sample_count
FROM (SELECT a.*,
             coalesce(abs(a.start_state) < 9e999 AND abs(a.end_state) < 9e999 AND
                      NOT EXISTS(SELECT 1 FROM samples s WHERE s.attempt_id = a.id AND NOT abs(s.state) < 9e999),
                      0) AS known
      FROM attempts a);
INSERT INTO samples_v2(attempt_id, seq, t_s, state, state_known, effort)
SELECT s.attempt_id, s.seq, s.t_s, CASE WHEN a.state_known = 0 THEN NULL ELSE s.state END,
       CASE WHEN a.state_known = 0 THEN 0 ELSE 1 END, s.effort
FROM samples s LEFT JOIN attempts_v2 a ON a.id = s.attempt_id;
DELETE FROM effort_bins WHERE attempt_id IN (SELECT id FROM attempts_v2 WHERE state_known = 0);
DROP TABLE samples;
DROP TABLE attempts;
ALTER TABLE samples_v2 RENAME TO samples;
ALTER TABLE attempts_v2 RENAME TO attempts;
)SQL";

}  // namespace

void createSchema(sqlite3* db, const std::string& path)
{
  execSql(db, path, kTablesOfBothVersions);
  execSql(db, path, (std::string("CREATE TABLE attempts") + kAttemptsColumns + ";").c_str());
  execSql(db, path, (std::string("CREATE TABLE samples") + kSamplesColumns + ";").c_str());
  execSql(db, path, kIndexesAndTriggers);
  execSql(db, path, "INSERT INTO meta(key, value) VALUES('created_by', 'adaptive_bt'), ('schema_version', '2')");
  execSql(db, path, "PRAGMA user_version=2");
}

void migrateFromVersion1(sqlite3* db, const std::string& path)
{
  // SQLite cannot drop NOT NULL with ALTER TABLE: build the new tables, copy, drop the old,
  // rename (the order SQLite's documentation gives, so references by name stay valid).
  execSql(db, path, (std::string("CREATE TABLE attempts_v2") + kAttemptsColumns + ";").c_str());
  execSql(db, path, (std::string("CREATE TABLE samples_v2") + kSamplesColumns + ";").c_str());
  execSql(db, path, kCopyVersion1Rows);
  execSql(db, path, kIndexesAndTriggers);
  execSql(db, path,
          "UPDATE meta SET value = '2' WHERE key = 'schema_version';"
          "INSERT OR REPLACE INTO meta(key, value) VALUES('migrated_from_1_utc', "
          "strftime('%Y-%m-%dT%H:%M:%fZ','now'))");
  execSql(db, path, "PRAGMA user_version=2");
}

}  // namespace sqlite_store
}  // namespace adaptive_bt
