#pragma once
// Minimal reader for tests/data/linsub_reference.json (test support only).
#include <complex>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tf_test {

inline std::string read_reference_json() {
    std::ifstream in(std::string(TURBOFLUTTER_TEST_DATA_DIR) + "/linsub_reference.json");
    if (!in) throw std::runtime_error("cannot open linsub_reference.json");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// All {"re": a, "im": b} pairs after `key` up to the next key at the same depth named `until`
// (or the end of the text).
inline std::vector<std::complex<double>> complex_list(const std::string& js, const std::string& key,
                                                      const std::string& until) {
    std::size_t pos = js.find("\"" + key + "\"");
    if (pos == std::string::npos) throw std::runtime_error("key not found: " + key);
    std::size_t end = until.empty() ? js.size() : js.find("\"" + until + "\"", pos);
    if (end == std::string::npos) end = js.size();
    std::vector<std::complex<double>> out;
    while (true) {
        std::size_t r = js.find("\"re\"", pos);
        if (r == std::string::npos || r > end) break;
        std::size_t i = js.find("\"im\"", r);
        const double re = std::stod(js.substr(js.find(':', r) + 1));
        const double im = std::stod(js.substr(js.find(':', i) + 1));
        out.emplace_back(re, im);
        pos = i + 4;
    }
    return out;
}

inline std::vector<double> number_list(const std::string& js, const std::string& key) {
    std::size_t pos = js.find("\"" + key + "\"");
    if (pos == std::string::npos) throw std::runtime_error("key not found: " + key);
    std::size_t open = js.find('[', pos), close = js.find(']', open);
    std::vector<double> out;
    std::stringstream ss(js.substr(open + 1, close - open - 1));
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
    return out;
}

}  // namespace tf_test
