-- An experience store of schema version 1, as adaptive_bt wrote it before unknown task states
-- existed (REAL NOT NULL states, no state_known flag). Fixture for the v1 -> v2 migration tests
-- (test/unit/experience_store_test.cpp, test/cli/adaptive_cli_test.sh): written by hand, not by
-- today's code. Two trials of 'tighten' (trial 3 with offset 8.5 and a result), three attempts.
-- Attempt 20's estimator gave an infinite end state and one infinite sample state (9e999 is
-- +Inf in SQLite): version 1 could not say "unknown". Efforts are little-endian doubles.
PRAGMA journal_mode=WAL;
BEGIN;
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE tasks(task TEXT PRIMARY KEY, state_bin_width REAL NOT NULL, joint_names TEXT NOT NULL);
CREATE TABLE trials(id INTEGER PRIMARY KEY, run TEXT NOT NULL, task TEXT NOT NULL, ablation TEXT NOT NULL,
                    device_instance TEXT NOT NULL, seed INTEGER NOT NULL, trial_index INTEGER NOT NULL,
                    started_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));
CREATE TABLE trial_results(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), success INTEGER NOT NULL,
                           reason TEXT NOT NULL, counted_attempts INTEGER NOT NULL, duration_s REAL NOT NULL);
CREATE TABLE state_offsets(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), offset REAL NOT NULL);
CREATE TABLE attempts(id INTEGER PRIMARY KEY, trial_id INTEGER NOT NULL REFERENCES trials(id),
                      attempt_index INTEGER NOT NULL, task TEXT NOT NULL, strategy TEXT NOT NULL,
                      parameter REAL NOT NULL, params TEXT NOT NULL, start_state REAL NOT NULL,
                      end_state REAL NOT NULL, outcome TEXT NOT NULL, ended_by TEXT NOT NULL,
                      reason TEXT NOT NULL, cause TEXT NOT NULL, started_at_s REAL NOT NULL,
                      duration_s REAL NOT NULL, sample_count INTEGER NOT NULL);
CREATE INDEX attempts_by_task_strategy ON attempts(task, strategy, trial_id);
CREATE INDEX attempts_by_trial ON attempts(trial_id, attempt_index);
CREATE TABLE attempt_accounting(attempt_id INTEGER PRIMARY KEY REFERENCES attempts(id), counted INTEGER NOT NULL);
CREATE TABLE samples(attempt_id INTEGER NOT NULL, seq INTEGER NOT NULL, t_s REAL NOT NULL, state REAL NOT NULL,
                     effort BLOB NOT NULL, PRIMARY KEY(attempt_id, seq)) WITHOUT ROWID;
CREATE TABLE effort_bins(attempt_id INTEGER NOT NULL, bin INTEGER NOT NULL, samples INTEGER NOT NULL,
                         max_abs_effort BLOB NOT NULL, PRIMARY KEY(attempt_id, bin)) WITHOUT ROWID;
INSERT INTO meta VALUES('created_by', 'adaptive_bt'), ('schema_version', '1');
INSERT INTO tasks VALUES('tighten', 0.05, 'wrist;elbow'), ('press', 0.5, 'wrist');
INSERT INTO trials VALUES(3, 'run', 'tighten', 'C', 'needle_1', 7, 0, '2024-05-01T10:00:00.000Z'),
                         (8, 'run', 'tighten', 'C', 'needle_1', 8, 1, '2024-05-01T10:05:00.000Z');
INSERT INTO trial_results VALUES(3, 1, '', 1, 12.5);
INSERT INTO state_offsets VALUES(3, 8.5);
INSERT INTO attempts VALUES
  (10, 3, 0, 'tighten', 'low_torque', 1.0, 'speed=1', 12.5, 10.5, 'strategy_finished', '', 'finished', 'not_counted',
   0.0, 5.0, 3),
  (11, 3, 1, 'tighten', 'high_torque', 0.5, '', 10.5, 8.5, 'task_complete', '', 'task complete', 'counted',
   5.0, 7.5, 2),
  (20, 8, 0, 'tighten', 'low_torque', 1.0, 'speed=1', 12.5, 9e999, 'condition_fired', 'effort', 'wrist over limit',
   'strategy_switch', 0.0, 2.0, 2);
INSERT INTO attempt_accounting VALUES(10, 0), (11, 1);
INSERT INTO samples VALUES
  (10, 0, 0.0, 12.5, X'000000000000F03F00000000000008C0'),
  (10, 1, 2.5, 11.5, X'00000000000000400000000000000CC0'),
  (10, 2, 5.0, 10.5, X'000000000000184000000000000010C0'),
  (11, 0, 0.0, 10.5, X'0000000000001C400000000000000040'),
  (11, 1, 7.5, 8.5, X'00000000000033400000000000000440'),
  (20, 0, 0.0, 12.5, X'000000000000F83F000000000000F03F'),
  (20, 1, 2.0, 9e999, X'0000000000003E40000000000000F03F');
INSERT INTO effort_bins VALUES
  (10, 250, 1, X'000000000000F03F0000000000000840'),
  (10, 230, 1, X'00000000000000400000000000000C40'),
  (10, 210, 1, X'00000000000018400000000000001040'),
  (11, 210, 1, X'0000000000001C400000000000000040'),
  (11, 170, 1, X'00000000000033400000000000000440'),
  (20, 250, 1, X'000000000000F83F000000000000F03F');
PRAGMA user_version=1;
COMMIT;
