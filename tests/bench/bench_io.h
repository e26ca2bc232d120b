#pragma once
// What the benchmarks share: medians, CSV and number formatting, atomic file writes, the gnuplot
// call that draws a CSV into a PNG (outputs through sky/model/output_file.h).
#include <string>
#include <vector>

namespace sky::bench {

double median(std::vector<double> v);
std::string csvField(const std::string& s);            // quoted when it holds , " or a newline
std::string num(double v, int precision = 6);          // shortest round-trip-ish text
std::string fixed(double v, int decimals);             // printf("%.*f")
void writeFileAtomically(const std::string& path, const std::string& text);  // --out
// gnuplot -e "csv='...'; png='...'" script, into a temporary PNG renamed once gnuplot exits 0.
void writePlot(const std::string& csv, const std::string& png, const std::string& script);

}  // namespace sky::bench
