// Benchmark helper: a one-line description of the machine (host name, CPU model, hardware
// threads) printed with every benchmark's figures.
#pragma once

#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

inline std::string machine() {
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    std::string cpu = "unknown CPU";
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    return std::string(host) + ", " + cpu + ", " + std::to_string(std::thread::hardware_concurrency()) +
           " hardware threads";
}
