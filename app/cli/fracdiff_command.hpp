#pragma once
/// \file
/// `robosmc fracdiff --order Q --step H [--terms N | --full | --fast [--tol EPS]] [--caputo]
///  < in.csv > out.csv`: applies a fractional operator of the library to a sampled signal, so a
/// user can check it against another tool.
///
/// Input: CSV with a header row (two columns, e.g. `t,value`), then one `t,value` row per sample,
/// uniformly spaced by H (checked: a row whose step disagrees with --step is an error). Blank lines
/// are skipped. Output: `t,value` with the same t column (as written in the input) and the
/// operator's value at each sample (17 significant digits).
/// Memory: --terms N is the paper's truncated operator (Wang 2020, eq. (35)); --full (the default)
/// the exact full-memory GL sum; --fast the sum-of-exponentials operator with relative tolerance
/// --tol (default 1e-6), sized for the length of the input. --caputo subtracts the first value.
/// Exit status 2 with one message on stderr for bad input (naming the line and what is wrong).

#include <cstddef>
#include <iosfwd>

namespace robosmc::app {

struct FracdiffOptions {
  enum class Memory { full, terms, fast };
  double order = 0.0;            ///< q [-]
  double step = 0.0;             ///< h [s]
  Memory memory = Memory::full;  ///< which operator
  std::size_t terms = 50;        ///< N for Memory::terms [samples]
  double tolerance = 1e-6;       ///< relative tolerance for Memory::fast [-]
  bool caputo = false;           ///< subtract the initial value (q > 0)
};


/// Runs the command on streams; returns the exit status (0, or 2 for bad input / options).
int run_fracdiff(const FracdiffOptions& options, std::istream& in, std::ostream& out,
                 std::ostream& err);

}  // namespace robosmc::app
