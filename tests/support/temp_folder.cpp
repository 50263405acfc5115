// SPDX-License-Identifier: MIT
#include "temp_folder.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>

namespace lumigraph::test {

namespace {

std::string folder_name() {
    static std::atomic<int> made{0};
    std::ostringstream name;
    name << "lumigraph";
    if (const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info())
        name << '_' << info->test_suite_name() << '_' << info->name();
    name << '_' << ::getpid() << '_' << made++;
    std::string s = name.str();
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    return s;
}

} // namespace

TempFolder::TempFolder() : m_path(std::filesystem::temp_directory_path() / folder_name()) {
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
}

TempFolder::~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
}

std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

} // namespace lumigraph::test
