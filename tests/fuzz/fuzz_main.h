/// What every libFuzzer target shares: a QCoreApplication for the Qt readers, and a broken
/// invariant turned into an abort (libFuzzer keeps the input as a crash).
#pragma once

#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
    static QCoreApplication app(*argc, *argv);
    return 0;
}

namespace zermelo::fuzz {

inline int report(const std::string& broken)
{
    if (broken.empty())
        return 0;
    std::fprintf(stderr, "zermelo fuzz: invariant broken: %s\n", broken.c_str());
    std::abort();
}

} // namespace zermelo::fuzz
