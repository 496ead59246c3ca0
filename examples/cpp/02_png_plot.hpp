#pragma once
// Minimal dependency-free line-plot writer for the C++ energy examples (02-04): draws damping
// curves with stable (green, y > 0) / unstable (red, y < 0) shading, dashed vertical markers
// (acoustic resonances), axes with numeric tick labels and a caption in a 5x7 bitmap font, and
// writes an uncompressed PNG (stored deflate blocks; CRC-32 and Adler-32 computed here).
// Example code only: the library itself has no plotting.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace example_png {

struct Rgb {
    std::uint8_t r, g, b;
};

class Canvas {
public:
    Canvas(int w, int h) : w_(w), h_(h), px_(static_cast<size_t>(w) * h * 3, 255) {}
    int width() const { return w_; }
    int height() const { return h_; }

    void set(int x, int y, Rgb c) {
        if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
        const size_t i = (static_cast<size_t>(y) * w_ + x) * 3;
        px_[i] = c.r;
        px_[i + 1] = c.g;
        px_[i + 2] = c.b;
    }
    void fill(int x0, int y0, int x1, int y1, Rgb c) {
        for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
            for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, c);
    }
    void line(double x0, double y0, double x1, double y1, Rgb c, int thick = 1, int dash = 0) {
        const double len = std::hypot(x1 - x0, y1 - y0);
        const int n = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
        for (int i = 0; i <= n; ++i) {
            const double t = static_cast<double>(i) / n;
            if (dash > 0 && static_cast<int>(t * len / dash) % 2 == 1) continue;
            const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
            const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
            for (int dy = -(thick / 2); dy <= (thick - 1) / 2; ++dy)
                for (int dx = -(thick / 2); dx <= (thick - 1) / 2; ++dx) set(x + dx, y + dy, c);
        }
    }
    // 5x7 glyphs, scale s; unknown characters are drawn as blanks.
    void text(int x, int y, const std::string& s, Rgb c, int scale = 1) {
        for (char ch : s) {
            const std::array<std::uint8_t, 7>& g = glyph(ch);
            for (int row = 0; row < 7; ++row)
                for (int col = 0; col < 5; ++col)
                    if (g[static_cast<size_t>(row)] & (0x10 >> col)) fill(x + col * scale, y + row * scale,
                                                                         x + col * scale + scale - 1,
                                                                         y + row * scale + scale - 1, c);
            x += 6 * scale;
        }
    }
    static int text_width(const std::string& s, int scale = 1) { return static_cast<int>(s.size()) * 6 * scale; }

    bool write_png(const std::string& path) const {
        std::vector<std::uint8_t> raw;
        raw.reserve(static_cast<size_t>(h_) * (w_ * 3 + 1));
        for (int y = 0; y < h_; ++y) {
            raw.push_back(0);  // filter: none
            raw.insert(raw.end(), px_.begin() + static_cast<long>(y) * w_ * 3,
                       px_.begin() + static_cast<long>(y + 1) * w_ * 3);
        }
        std::vector<std::uint8_t> z = {0x78, 0x01};  // zlib header, stored blocks
        for (size_t pos = 0; pos < raw.size() || raw.empty();) {
            const size_t n = std::min<size_t>(65535, raw.size() - pos);
            const bool last = pos + n >= raw.size();
            z.push_back(last ? 1 : 0);
            z.push_back(static_cast<std::uint8_t>(n & 0xff));
            z.push_back(static_cast<std::uint8_t>(n >> 8));
            z.push_back(static_cast<std::uint8_t>(~n & 0xff));
            z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
            z.insert(z.end(), raw.begin() + static_cast<long>(pos), raw.begin() + static_cast<long>(pos + n));
            pos += n;
            if (last) break;
        }
        std::uint32_t a = 1, b = 0;
        for (std::uint8_t v : raw) {
            a = (a + v) % 65521;
            b = (b + a) % 65521;
        }
        put32(z, (b << 16) | a);

        std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        std::vector<std::uint8_t> ihdr;
        put32(ihdr, static_cast<std::uint32_t>(w_));
        put32(ihdr, static_cast<std::uint32_t>(h_));
        ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB
        chunk(png, "IHDR", ihdr);
        chunk(png, "IDAT", z);
        chunk(png, "IEND", {});
        std::ofstream f(path, std::ios::binary);
        f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
        return static_cast<bool>(f);
    }

private:
    int w_, h_;
    std::vector<std::uint8_t> px_;

    static void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
        for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>((x >> s) & 0xff));
    }
    static std::uint32_t crc(const std::uint8_t* p, size_t n, std::uint32_t c = 0xffffffffu) {
        for (size_t i = 0; i < n; ++i) {
            c ^= p[i];
            for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
        }
        return c;
    }
    static void chunk(std::vector<std::uint8_t>& png, const char* type, const std::vector<std::uint8_t>& data) {
        put32(png, static_cast<std::uint32_t>(data.size()));
        std::vector<std::uint8_t> td(type, type + 4);
        td.insert(td.end(), data.begin(), data.end());
        png.insert(png.end(), td.begin(), td.end());
        put32(png, crc(td.data(), td.size()) ^ 0xffffffffu);
    }
    static const std::array<std::uint8_t, 7>& glyph(char ch) {
        static const std::array<std::uint8_t, 7> blank = {0, 0, 0, 0, 0, 0, 0};
        struct G {
            char c;
            std::array<std::uint8_t, 7> rows;
        };
        static const G font[] = {
            {'0', {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}}, {'1', {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}},
            {'2', {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}}, {'3', {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}},
            {'4', {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}}, {'5', {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}},
            {'6', {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}}, {'7', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
            {'8', {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}}, {'9', {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}},
            {'-', {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}}, {'+', {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}},
            {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}}, {',', {0x00, 0x00, 0x00, 0x00, 0x0c, 0x04, 0x08}},
            {'=', {0x00, 0x00, 0x1f, 0x00, 0x1f, 0x00, 0x00}}, {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
            {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}}, {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
            {'[', {0x0e, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0e}}, {']', {0x0e, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0e}},
            {':', {0x00, 0x0c, 0x0c, 0x00, 0x0c, 0x0c, 0x00}}, {'<', {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}},
            {'>', {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},
            {'A', {0x0e, 0x11, 0x11, 0x11, 0x1f, 0x11, 0x11}}, {'B', {0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e}},
            {'C', {0x0e, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0e}}, {'D', {0x1c, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1c}},
            {'E', {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f}}, {'F', {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x10}},
            {'G', {0x0e, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0f}}, {'H', {0x11, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}},
            {'I', {0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0c}},
            {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f}},
            {'M', {0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
            {'O', {0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}}, {'P', {0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10}},
            {'Q', {0x0e, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0d}}, {'R', {0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11}},
            {'S', {0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e}}, {'T', {0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
            {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0a, 0x04}},
            {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0a}}, {'X', {0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11}},
            {'Y', {0x11, 0x11, 0x11, 0x0a, 0x04, 0x04, 0x04}}, {'Z', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f}},
        };
        const char up = (ch >= 'a' && ch <= 'z') ? static_cast<char>(ch - 'a' + 'A') : ch;
        for (const G& g : font)
            if (g.c == up) return g.rows;
        return blank;
    }
};

/// Damping curve plot: x/y data, dashed vertical markers, stable/unstable shading about y = 0.
struct CurvePlot {
    std::vector<double> x, y;
    std::vector<double> markers;  // dashed vertical lines (e.g. acoustic resonances)
    std::string title, xlabel, ylabel;
    double x_tick = 0.0;  // 0: automatic

    bool write(const std::string& path, int w = 900, int h = 540) const {
        Canvas c(w, h);
        const int l = 90, r = w - 25, t = 66, b = h - 60;
        double x0 = *std::min_element(x.begin(), x.end()), x1 = *std::max_element(x.begin(), x.end());
        double y0 = std::min(0.0, *std::min_element(y.begin(), y.end()));
        double y1 = std::max(0.0, *std::max_element(y.begin(), y.end()));
        const double pad = 0.08 * (y1 > y0 ? y1 - y0 : 1.0);
        y0 -= pad;
        y1 += pad;
        auto X = [&](double v) { return l + (v - x0) / (x1 - x0) * (r - l); };
        auto Y = [&](double v) { return b - (v - y0) / (y1 - y0) * (b - t); };
        const int yz = static_cast<int>(std::lround(Y(0.0)));
        c.fill(l, t, r, yz, {232, 245, 232});  // stable: damping > 0
        c.fill(l, yz, r, b, {250, 230, 230});  // unstable: damping < 0
        // y ticks
        const double ystep = nice_step((y1 - y0) / 6.0);
        for (double v = std::ceil(y0 / ystep) * ystep; v <= y1 + 1e-12; v += ystep) {
            const double yy = Y(v);
            c.line(l, yy, r, yy, {215, 215, 215});
            const std::string s = fmt(std::abs(v) < 1e-12 ? 0.0 : v, ystep);
            c.text(l - 8 - Canvas::text_width(s, 2), static_cast<int>(yy) - 7, s, {0, 0, 0}, 2);
        }
        const double xstep = x_tick > 0.0 ? x_tick : nice_step((x1 - x0) / 8.0);
        for (double v = std::ceil(x0 / xstep - 1e-9) * xstep; v <= x1 + 1e-9; v += xstep) {
            const double xx = X(v);
            c.line(xx, t, xx, b, {215, 215, 215});
            const std::string s = fmt(v, xstep);
            c.text(static_cast<int>(xx) - Canvas::text_width(s, 2) / 2, b + 8, s, {0, 0, 0}, 2);
        }
        c.line(l, Y(0.0), r, Y(0.0), {0, 0, 0}, 2);
        for (double m : markers)
            if (m >= x0 && m <= x1) c.line(X(m), t, X(m), b, {110, 110, 110}, 2, 8);
        // unstable parts filled, then the curve
        for (size_t i = 0; i < x.size(); ++i)
            if (y[i] < 0.0) c.line(X(x[i]), Y(0.0), X(x[i]), Y(y[i]), {235, 150, 150}, 3);
        for (size_t i = 1; i < x.size(); ++i) c.line(X(x[i - 1]), Y(y[i - 1]), X(x[i]), Y(y[i]), {31, 119, 180}, 3);
        // frame and labels
        c.line(l, t, r, t, {0, 0, 0});
        c.line(l, b, r, b, {0, 0, 0});
        c.line(l, t, l, b, {0, 0, 0});
        c.line(r, t, r, b, {0, 0, 0});
        c.text((w - Canvas::text_width(title, 2)) / 2, 12, title, {0, 0, 0}, 2);
        c.text((l + r - Canvas::text_width(xlabel, 2)) / 2, h - 26, xlabel, {0, 0, 0}, 2);
        c.text(8, t - 22, ylabel, {0, 0, 0}, 2);
        c.text(r - Canvas::text_width("STABLE", 2) - 6, t + 6, "STABLE", {30, 120, 30}, 2);
        c.text(r - Canvas::text_width("UNSTABLE", 2) - 6, b - 20, "UNSTABLE", {180, 30, 30}, 2);
        return c.write_png(path);
    }

    static double nice_step(double raw) {
        const double p = std::pow(10.0, std::floor(std::log10(raw)));
        const double m = raw / p;
        return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
    }
    static std::string fmt(double v, double step) {
        const int dec = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.*f", dec, v);
        return buf;
    }
};

/// Output file from argv[1]: a *.png path is used as is, anything else is a directory; default ".".
inline std::string output_path(int argc, char** argv, const std::string& default_name) {
    std::string arg = argc > 1 ? argv[1] : ".";
    if (arg.size() > 4 && (arg.substr(arg.size() - 4) == ".png" || arg.substr(arg.size() - 4) == ".PNG")) {
        const std::filesystem::path parent = std::filesystem::path(arg).parent_path();
        std::error_code ec;
        if (!parent.empty()) std::filesystem::create_directories(parent, ec);
        return arg;
    }
    std::error_code ec;
    std::filesystem::create_directories(arg, ec);
    return (std::filesystem::path(arg) / default_name).string();
}

}  // namespace example_png
