// Benchmark helpers: the CPU model and a one-line description of the machine (host name, CPU
// model, hardware threads) printed with every benchmark's figures.
#pragma once

#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

/// The "model name" of /proc/cpuinfo ("unknown CPU" where there is none).
inline std::string cpu_name() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            const auto pos = line.find(':');
            return pos == std::string::npos ? line : line.substr(pos + 2);
        }
    return "unknown CPU";
}

/// "host, CPU model, N hardware threads".
inline std::string machine() {
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    return std::string(host) + ", " + cpu_name() + ", " + std::to_string(std::thread::hardware_concurrency()) +
           " hardware threads";
}
