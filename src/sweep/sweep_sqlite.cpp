// table.sqlite (see sweep_sqlite.hpp): the tidy table through SQLite's C API, one transaction.
#include "sweep/sweep_sqlite.hpp"

#include <sqlite3.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "sweep/sweep_dir.hpp"

namespace armbench::sweep {
namespace {

namespace fs = std::filesystem;
using Record = std::vector<std::string>;

// RFC 4180 records, as csv_field (sweep_table.hpp) writes them: a quoted field may hold commas,
// doubled quotes and newlines.
std::vector<Record> parse_csv(const std::string& text) {
  std::vector<Record> records;
  Record record;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',' || c == '\n') {
      record.push_back(std::move(field));
      field.clear();
      if (c == '\n') {
        records.push_back(std::move(record));
        record.clear();
      }
    } else {
      field += c;
    }
  }
  return records;
}

enum class Kind { Integer, Boolean, Real, Text };

bool is_integer(const std::string& s) {
  if (s.empty() || s.size() > 18) return false;
  const std::size_t from = s[0] == '-' ? 1 : 0;
  return from < s.size() && s.find_first_not_of("0123456789", from) == std::string::npos;
}

bool is_real(const std::string& s, double& v) {
  if (s.empty() || s.find_first_of(" \t\n") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0;
}

// The narrowest kind every non-empty value of column `c` is (an empty column: TEXT).
Kind column_kind(const std::vector<Record>& records, std::size_t c) {
  bool any = false, integer = true, boolean = true, real = true;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const std::string& s = c < records[r].size() ? records[r][c] : std::string();
    if (s.empty()) continue;
    any = true;
    double v = 0.0;
    integer = integer && is_integer(s);
    boolean = boolean && (s == "true" || s == "false");
    real = real && is_real(s, v);
  }
  if (!any) return Kind::Text;
  if (integer) return Kind::Integer;
  if (boolean) return Kind::Boolean;
  return real ? Kind::Real : Kind::Text;
}

const char* sql_type(Kind k) {
  switch (k) {
    case Kind::Integer:
    case Kind::Boolean:
      return "INTEGER";
    case Kind::Real:
      return "REAL";
    case Kind::Text:
      break;
  }
  return "TEXT";
}

std::string quoted_name(const std::string& name) {  // an SQL identifier: "parameters.sofc.gamma"
  std::string s = "\"";
  for (char c : name) s += c == '"' ? std::string("\"\"") : std::string(1, c);
  return s + "\"";
}

class Database {
 public:
  explicit Database(const fs::path& file) : file_(file) {
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK)
      fail("cannot be created");
  }
  ~Database() {
    for (sqlite3_stmt* s : statements_) sqlite3_finalize(s);
    sqlite3_close(db_);
  }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql) {
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail("SQL failed");
  }
  sqlite3_stmt* prepare(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) fail("SQL failed");
    statements_.push_back(s);
    return s;
  }
  void step(sqlite3_stmt* s) {
    if (sqlite3_step(s) != SQLITE_DONE) fail("insert failed");
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(file_.string() + ": " + what + ": " + (db_ ? sqlite3_errmsg(db_) : "out of memory"));
  }

 private:
  fs::path file_;
  sqlite3* db_ = nullptr;
  std::vector<sqlite3_stmt*> statements_;
};

void bind_value(sqlite3_stmt* s, int i, const std::string& v, Kind k) {
  double real = 0.0;
  if (v.empty()) {
    sqlite3_bind_null(s, i);
  } else if (k == Kind::Integer) {
    sqlite3_bind_int64(s, i, std::strtoll(v.c_str(), nullptr, 10));
  } else if (k == Kind::Boolean) {
    sqlite3_bind_int(s, i, v == "true" ? 1 : 0);
  } else if (k == Kind::Real && is_real(v, real)) {
    sqlite3_bind_double(s, i, real);
  } else {
    sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
}

void write_tidy(Database& db, const std::vector<Record>& records) {
  if (records.empty()) return;
  const Record& header = records.front();
  std::vector<Kind> kinds;
  std::string columns, marks;
  for (std::size_t c = 0; c < header.size(); ++c) {
    kinds.push_back(column_kind(records, c));
    columns += (c ? ", " : "") + quoted_name(header[c]) + " " + sql_type(kinds.back());
    marks += c ? ", ?" : "?";
  }
  db.exec("CREATE TABLE tidy (" + columns + ")");
  sqlite3_stmt* insert = db.prepare("INSERT INTO tidy VALUES (" + marks + ")");
  for (std::size_t r = 1; r < records.size(); ++r) {
    for (std::size_t c = 0; c < header.size(); ++c)
      bind_value(insert, static_cast<int>(c + 1), c < records[r].size() ? records[r][c] : std::string(), kinds[c]);
    db.step(insert);
  }
}

void write_points(Database& db, const fs::path& dir, std::size_t points) {
  db.exec("CREATE TABLE points (point INTEGER PRIMARY KEY, status TEXT, overrides TEXT)");
  sqlite3_stmt* insert = db.prepare("INSERT INTO points VALUES (?, ?, ?)");
  for (std::size_t p = 0; p < points; ++p) {
    sqlite3_bind_int64(insert, 1, static_cast<sqlite3_int64>(p));
    std::ifstream in(point_file(dir, p, ".json"), std::ios::binary);
    const nlohmann::json m = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (m.is_object() && m.contains("status")) {
      bind_value(insert, 2, m.value("status", ""), Kind::Text);
      bind_value(insert, 3, m.value("overrides", nlohmann::json::array()).dump(), Kind::Text);
    } else {
      bind_value(insert, 2, "missing", Kind::Text);
    }
    db.step(insert);
  }
}

}  // namespace

void write_sqlite_table(const fs::path& dir, const std::string& table_csv, std::size_t points) {
  const fs::path file = dir / kSqliteFileName;
  const fs::path tmp = file.string() + ".tmp";
  fs::remove(tmp);  // a leftover of a killed write
  try {
    {
      Database db(tmp);
      db.exec("PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF; BEGIN");
      write_tidy(db, parse_csv(table_csv));
      write_points(db, dir, points);
      db.exec("COMMIT");
    }
    fs::rename(tmp, file);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace armbench::sweep
