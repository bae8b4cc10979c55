// Issue 19 item 10: the project's docs and comments never send a reader to a file outside the
// repository (the specification the project was written from is not in it): no README,
// source comment, script or build file names DESIGN.md or the paper's text file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool is_project_text(const fs::path& p) {
    const std::string ext = p.extension().string();
    const std::string name = p.filename().string();
    return ext == ".md" || ext == ".cpp" || ext == ".hpp" || ext == ".py" || ext == ".sh" || ext == ".cmake" ||
           ext == ".json" || ext == ".in" || name == "CMakeLists.txt" || (ext.empty() && p.parent_path().filename() == "tools");
}

TEST(Docs, NeverPointOutsideTheRepository) {
    const fs::path root(MHT_SOURCE_DIR);
    std::vector<std::string> hits;
    int scanned = 0;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
        const std::string name = it->path().filename().string();
        if (it->is_directory() && (name == ".git" || name == "build" || name == "out" || name == "corpus")) {
            it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file() || !is_project_text(it->path())) continue;
        if (it->path().filename() == "docs_self_contained_test.cpp") continue;  // names the strings
        ++scanned;
        std::ifstream in(it->path());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            for (const char* outside : {"DESIGN.md", "DESIGN's", "paper.txt", "/work/shared"})
                if (line.find(outside) != std::string::npos)
                    hits.push_back(fs::relative(it->path(), root).string() + ":" + std::to_string(n) + ": " + line);
    }
    EXPECT_GT(scanned, 200) << "the scan found too few files to mean anything";
    std::ostringstream all;
    for (const std::string& h : hits) all << h << "\n";
    EXPECT_TRUE(hits.empty()) << all.str();
}

}  // namespace
