#pragma once
// table.sqlite: the sweep's tidy table (table.csv) as an SQLite database, for SQL, pandas.read_sql
// or R's DBI, written beside table.csv whenever table.csv is (armbench sweep, sweep merge).
//
// Input : the table's CSV text (sweep_table.hpp: the header and the point files' rows) and the
//         point manifests (points/pNNNNNN.json) of the points it holds.
// Output: <dir>/table.sqlite with two tables, built under <dir>/table.sqlite.tmp and renamed:
//   tidy    the CSV's columns in the CSV's order and its rows in its order (rowid = row number,
//           from 1); a column's type is what all its values are: INTEGER (point, cycle, reported:
//           true = 1, false = 0), REAL (every metric, numeric axis values), else TEXT (case,
//           channel, class, status, error, non-numeric axis values such as [1, 2]); an empty CSV
//           field is NULL. Deterministic: the same table gives the same query results.
//   points  point INTEGER PRIMARY KEY, status TEXT (the point manifest's: ok, failed; "missing"
//           for a point a partial merge lacks), overrides TEXT (a JSON array of its KEY=VALUE, as
//           --set takes them; NULL when missing).
// Errors: std::runtime_error naming the file (SQLite's message); the temporary file is removed.
#include <cstddef>
#include <filesystem>
#include <string>

namespace armbench::sweep {

inline constexpr const char* kSqliteFileName = "table.sqlite";

/// `points`: the sweep's point count (every point 0..points-1 gets a row of `points`).
void write_sqlite_table(const std::filesystem::path& dir, const std::string& table_csv, std::size_t points);

}  // namespace armbench::sweep
