// A thin RAII layer over libsqlite3: a connection and prepared statements
// whose failures become SiteError naming the site file. Nothing of the
// GeoPackage layout is here (site.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace tin::session {

class Statement;

class Database {
 public:
  enum class Mode { read_write, create };
  // Opens (or, with Mode::create, creates) the file. `busy_timeout_ms` is how
  // long a statement waits for another connection's lock before it fails.
  Database(const std::filesystem::path& path, Mode mode, int busy_timeout_ms);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  const std::string& name() const { return name_; }
  // Runs statements without results (several, separated by ';').
  void execute(const std::string& sql);
  Statement prepare(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  // Throws SiteError naming the file: "PATH: what (sqlite's message)".
  [[noreturn]] void fail(const std::string& what, int code) const;
  void set_busy_timeout(int milliseconds);
  sqlite3* handle() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::string name_;
};

class Statement {
 public:
  Statement(Database& db, sqlite3_stmt* statement) : db_(&db), statement_(statement) {}
  ~Statement();
  Statement(Statement&& other) noexcept : db_(other.db_), statement_(other.statement_) { other.statement_ = nullptr; }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based, as in SQL.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind_blob(int index, std::span<const std::uint8_t> blob);
  Statement& bind_null(int index);
  Statement& bind(int index, const std::optional<double>& value) {
    return value ? bind(index, *value) : bind_null(index);
  }
  // True while there is a row; false when done.
  bool step();
  // step() for statements without results, then reset() for the next binding.
  void run();
  void reset();

  bool is_null(int column) const;
  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::span<const std::uint8_t> blob(int column) const;

 private:
  Database* db_;
  sqlite3_stmt* statement_;
};

// Writing many rows: a statement's start and end cost about what a small
// row does (and one on an AUTOINCREMENT table reads and writes its
// sqlite_sequence row once, whatever its rows), so rows go `group` to a
// statement.
//
// "(?, ?, ?), (?, ?, ?)": the placeholders of `rows` rows of `columns`
// values, for `INSERT ... VALUES` (one row of n: an `IN` list of n).
std::string placeholder_rows(int columns, std::size_t rows);

// Binds and runs `count` rows, `group` rows a statement through `many`
// (made with placeholder_rows(columns, group)) and the rest one by one
// through `one`. bind(statement, first parameter, row) binds one row.
template <class BindRow>
void run_rows(Statement& many, std::size_t group, Statement& one, int columns, std::size_t count, BindRow bind) {
  std::size_t done = 0;
  for (; done + group <= count; done += group) {
    for (std::size_t k = 0; k < group; ++k) bind(many, int(k) * columns + 1, done + k);
    many.run();
  }
  for (; done < count; ++done) {
    bind(one, 1, done);
    one.run();
  }
}

}  // namespace tin::session
