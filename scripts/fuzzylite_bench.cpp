// Times fuzzylite 6.0 on an FLL engine and FLD inputs, as `fzc bench` does: every row
// evaluated many times in process, the median of several batches, in nanoseconds per
// evaluation. Built and run by scripts/bench-fuzzylite.sh.
#include <fl/Headers.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: fuzzylite_bench ENGINE.fll DATA.fld [REPEATS]\n";
        return 2;
    }
    fl::Engine* engine = fl::FllImporter().fromFile(argv[1]);
    std::string status;
    if (!engine->isReady(&status)) {
        std::cerr << "engine not ready: " << status << "\n";
        return 1;
    }
    std::ifstream in(argv[2]);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::vector<double> row;
        std::string tok;
        bool numeric = true;
        while (ss >> tok) {
            try {
                row.push_back(fl::Op::toScalar(tok));
            } catch (...) {
                numeric = false;
            }
        }
        if (numeric && row.size() >= engine->numberOfInputVariables()) rows.push_back(row);
    }
    if (rows.empty()) {
        std::cerr << "no rows in " << argv[2] << "\n";
        return 1;
    }
    const std::size_t repeats = argc > 3 ? std::stoul(argv[3]) : 0;
    const std::size_t inputs = engine->numberOfInputVariables();
    double sink = 0;
    auto batch = [&](std::size_t times) {
        for (std::size_t t = 0; t < times; ++t) {
            for (const auto& row : rows) {
                for (std::size_t i = 0; i < inputs; ++i) engine->getInputVariable(i)->setValue(row[i]);
                engine->process();
                sink += engine->getOutputVariable(0)->getValue();
            }
        }
    };
    // Calibrate a batch to about 50 ms.
    std::size_t times = 1;
    for (;;) {
        auto t0 = std::chrono::steady_clock::now();
        batch(times);
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (ms > 50 || times > (1u << 24)) break;
        times *= 2;
    }
    if (repeats) times = repeats;
    std::vector<double> ns;
    for (int b = 0; b < 11; ++b) {
        auto t0 = std::chrono::steady_clock::now();
        batch(times);
        double total = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
        ns.push_back(total / double(times * rows.size()));
    }
    std::sort(ns.begin(), ns.end());
    std::cout << "rows: " << rows.size() << ", evaluations per batch: " << times * rows.size()
              << ", min " << ns.front() << " ns (checksum " << (sink != sink ? 0 : 1) << ")\n";
    std::cout << "ns per evaluation: " << ns[ns.size() / 2] << "\n";
    delete engine;
    return 0;
}
