#pragma once
// What the benchmarks share: medians, CSV and number formatting, atomic file writes, the gnuplot
// call that draws a CSV into a PNG, and the output-path checks of their flags.
#include <string>
#include <vector>

namespace sky::bench {

double median(std::vector<double> v);
std::string csvField(const std::string& s);            // quoted when it holds , " or a newline
std::string num(double v, int precision = 6);          // shortest round-trip-ish text
std::string fixed(double v, int decimals);             // printf("%.*f")
void writeFileAtomically(const std::string& path, const std::string& text);
// gnuplot -e "csv='...'; png='...'" script, into a temporary PNG renamed once gnuplot exits 0.
void writePlot(const std::string& csv, const std::string& png, const std::string& script);
// Throws sky::cli::UsageError naming `flag` unless `path` ends in `ext` and its directory is
// writable.
void checkWritable(const std::string& flag, const std::string& path, const std::string& ext);

}  // namespace sky::bench
