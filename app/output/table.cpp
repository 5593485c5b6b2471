#include "app/output/table.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace robosmc::app {
namespace {

std::string printf_double(const char* conversion, int precision, double v) {
  char buf[512];  // "%.Nf" of 1e308 needs 309 digits before the point
  std::snprintf(buf, sizeof buf, conversion, precision, v);
  return buf;
}

}  // namespace

Table::Table(std::vector<Column> columns, std::string indent)
    : columns_(std::move(columns)), indent_(std::move(indent)) {}

Table Table::markdown(const std::vector<std::string>& headers) {
  std::vector<Column> columns;
  for (std::size_t i = 0; i < headers.size(); ++i)
    columns.push_back({headers[i], 0, Align::left, i + 1 < headers.size() ? " | " : " |"});
  Table t(std::move(columns), "| ");
  t.markdown_ = true;
  return t;
}

std::string Table::line(const std::vector<std::string>& cells) const {
  if (cells.size() != columns_.size())
    throw std::invalid_argument("table row has " + std::to_string(cells.size()) +
                                " cells, expected " + std::to_string(columns_.size()));
  std::string s = indent_;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Column& c = columns_[i];
    const std::string pad(cells[i].size() < c.width ? c.width - cells[i].size() : 0, ' ');
    s += c.align == Align::left ? cells[i] + pad : pad + cells[i];
    s += c.after;
  }
  return s;
}

void Table::row(std::ostream& out, const std::vector<std::string>& cells) const {
  out << line(cells) << '\n';
}

void Table::header(std::ostream& out) const {
  std::vector<std::string> headers;
  for (const Column& c : columns_) headers.push_back(c.header);
  row(out, headers);
  if (!markdown_) return;
  out << '|';
  for (std::size_t i = 0; i < columns_.size(); ++i) out << "---|";
  out << '\n';
}

std::string format_scientific(double v, int significant) {
  return printf_double("%.*e", significant - 1, v);
}

std::string format_fixed(double v, int decimals) {
  return printf_double("%.*f", decimals, v);
}

std::string format_general(double v, int significant) {
  return printf_double("%.*g", significant, v);
}

}  // namespace robosmc::app
