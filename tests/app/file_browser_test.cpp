// The file dialogs' browser model and the Save / Load modes' checks, the recent files with DICOM
// series, and the script's "open" with a series: what the viewer's open path carries besides an
// input string.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/viewer/event_script.h"
#include "app/viewer/file_browser.h"
#include "app/viewer/recent_files.h"
#include "app/viewer/save_target.h"
#include "tests/support/error_message.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

class FileBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir = fs::temp_directory_path() / ("easel-browser-" + std::to_string(::getpid()) + "-" + test);
    fs::remove_all(dir);
    for (const char* d : {"beta", "Alpha", ".hidden-dir", "dicom"}) fs::create_directories(dir / d);
    for (const char* f : {"zeta.nii.gz", "Brain.NII", "scene.json", "b.mha", "notes.txt",
                          ".hidden.nrrd", "mesh.stl", "IM0001"})
      std::ofstream(dir / f) << "x";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  static std::vector<std::string> names(const FileBrowser& b) {
    std::vector<std::string> n;
    for (const BrowserEntry& e : b.entries()) n.push_back(e.directory ? e.name + "/" : e.name);
    return n;
  }
  fs::path dir;
};

TEST(FileBrowserFormats, OpenableFilesAreVolumesDicomSlicesAndScenes) {
  for (const char* f : {"a.vti", "a.vtk", "a.mha", "a.mhd", "a.nrrd", "a.nhdr", "a.nii",
                        "A.NII.GZ", "slice.dcm", "scene.json"})
    EXPECT_TRUE(isOpenableFile(f)) << f;
  for (const char* f : {"mesh.stl", "mesh.obj", "notes.txt", "IM0001", "a.gz", "nii"})
    EXPECT_FALSE(isOpenableFile(f)) << f;
}

TEST_F(FileBrowserTest, ListsDirectoriesFirstThenOpenableFilesCaseInsensitively) {
  FileBrowser b(dir);
  EXPECT_EQ(b.directory(), dir);
  EXPECT_EQ(names(b), (std::vector<std::string>{"Alpha/", "beta/", "dicom/", "b.mha", "Brain.NII",
                                                "scene.json", "zeta.nii.gz"}));
  b.setShowHidden(true);
  EXPECT_EQ(names(b), (std::vector<std::string>{".hidden-dir/", "Alpha/", "beta/", "dicom/",
                                                ".hidden.nrrd", "b.mha", "Brain.NII",
                                                "scene.json", "zeta.nii.gz"}));
  EXPECT_TRUE(b.entries()[0].hidden);
  b.setShowHidden(false);
  b.setAllFiles(true);
  EXPECT_EQ(names(b), (std::vector<std::string>{"Alpha/", "beta/", "dicom/", "b.mha", "Brain.NII",
                                                "IM0001", "mesh.stl", "notes.txt", "scene.json",
                                                "zeta.nii.gz"}));
  EXPECT_FALSE(b.entries()[5].openable);  // IM0001: a DICOM slice is opened through its folder
  EXPECT_TRUE(b.entries()[3].openable);
}

TEST_F(FileBrowserTest, EntersSelectsAndGoesUp) {
  FileBrowser b(dir / "beta" / "..");  // normalised: up() must reach the real parent
  EXPECT_EQ(b.directory(), dir);
  EXPECT_EQ(b.selectedPath(), dir);  // nothing selected: the directory
  b.select(3);
  ASSERT_TRUE(b.selected());
  EXPECT_EQ(b.selectedPath(), dir / "b.mha");
  b.enter(0);
  EXPECT_EQ(b.directory(), dir / "Alpha");
  EXPECT_TRUE(b.entries().empty());
  EXPECT_FALSE(b.selected());
  EXPECT_TRUE(b.up());
  EXPECT_EQ(b.directory(), dir);
  b.go("dicom");  // relative to where the browser is
  EXPECT_EQ(b.directory(), dir / "dicom");
  FileBrowser root("/");
  EXPECT_FALSE(root.up());
  EXPECT_EQ(root.directory(), fs::path("/"));
}

// Tests run as root here, where a mode of 000 does not stop listing: a file and a missing
// directory stand in for an unreadable one.
TEST_F(FileBrowserTest, ADirectoryThatCannotBeListedIsAnErrorNamingItAndNothingChanges) {
  FileBrowser b(dir);
  const std::string file = (dir / "notes.txt").string();
  EXPECT_EQ(test::inputErrorMessageOf([&] { b.go(file); })
                .rfind(file + ": cannot list the directory", 0),
            0u);
  EXPECT_EQ(b.directory(), dir);
  EXPECT_EQ(b.entries().size(), 7u);
  const std::string missing = (dir / "gone").string();
  EXPECT_EQ(test::inputErrorMessageOf([&] { FileBrowser nowhere(missing); })
                .rfind(missing + ": cannot list the directory", 0),
            0u);
  b.select(4);
  EXPECT_NE(test::errorMessageOf([&] { b.enter(4); }).find("is not a directory"),
            std::string::npos);
}

TEST_F(FileBrowserTest, AnExtensionFilterListsThoseFilesInsteadOfTheOpenableOnes) {
  std::ofstream(dir / "shot.PNG") << "x";
  std::ofstream(dir / "a.png") << "x";
  FileBrowser b(dir, {".png"});
  EXPECT_EQ(names(b), (std::vector<std::string>{"Alpha/", "beta/", "dicom/", "a.png", "shot.PNG"}));
  EXPECT_TRUE(b.entries()[3].openable);
  b.setAllFiles(true);  // widens as it does for Open
  EXPECT_EQ(b.entries().size(), 12u);
  FileBrowser json(dir, {".json"});
  EXPECT_EQ(names(json), (std::vector<std::string>{"Alpha/", "beta/", "dicom/", "scene.json"}));
  EXPECT_TRUE(hasExtension("a.NII.gz", {".png", ".nii.gz"}));
  EXPECT_FALSE(hasExtension("png", {".png"}));
  EXPECT_FALSE(hasExtension("a.png", {}));
}

TEST(SaveTargetName, TheExtensionIsAddedWhenMissing) {
  EXPECT_EQ(withExtension("shot", ".png"), "shot.png");
  EXPECT_EQ(withExtension("shot.png", ".png"), "shot.png");
  EXPECT_EQ(withExtension("shot.PNG", ".png"), "shot.PNG");
  EXPECT_EQ(withExtension("shot.jpg", ".png"), "shot.jpg.png");
  EXPECT_EQ(withExtension("tf", ""), "tf");
}

TEST_F(FileBrowserTest, SaveTargetsAreBareNamesInAnExistingDirectory) {
  SaveTarget t = checkSaveTarget(dir, "shot", ".png");
  EXPECT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.path, dir / "shot.png");
  EXPECT_FALSE(t.exists);
  t = checkSaveTarget(dir / "beta" / "..", "scene", ".json");  // an existing file: ask first
  EXPECT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.path, dir / "scene.json");
  EXPECT_TRUE(t.exists);
  t = checkSaveTarget(dir, "scene.JSON", ".json");  // no second extension
  EXPECT_EQ(t.path, dir / "scene.JSON");
  EXPECT_FALSE(t.exists);

  t = checkSaveTarget(dir, "", ".png");
  EXPECT_FALSE(t.ok());
  EXPECT_TRUE(t.path.empty());
  EXPECT_EQ(t.error, "no file name");
  t = checkSaveTarget(dir, "beta/shot", ".png");
  EXPECT_FALSE(t.ok());
  EXPECT_NE(t.error.find("cannot contain '/'"), std::string::npos) << t.error;
  for (const char* dots : {".", ".."}) {
    t = checkSaveTarget(dir, dots, "");
    EXPECT_FALSE(t.ok()) << dots;
  }
  t = checkSaveTarget(dir / "gone", "shot", ".png");
  EXPECT_EQ(t.error, (dir / "gone").string() + ": no such directory");
  t = checkSaveTarget(dir / "notes.txt", "shot", ".png");
  EXPECT_EQ(t.error, (dir / "notes.txt").string() + ": not a directory");
  t = checkSaveTarget(dir, "beta", "");  // the name of a directory there
  EXPECT_EQ(t.error, (dir / "beta").string() + " is a directory");
  t = checkSaveTarget(dir, "beta", ".json");  // the extension makes it another name
  EXPECT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.path, dir / "beta.json");
}

TEST_F(FileBrowserTest, LoadTargetsAreExistingFiles) {
  EXPECT_EQ(loadTargetError(dir / "scene.json"), "");
  EXPECT_EQ(loadTargetError(dir / "gone.json"), (dir / "gone.json").string() + ": no such file");
  EXPECT_EQ(loadTargetError(dir / "beta"), (dir / "beta").string() + " is a directory");
  EXPECT_EQ(loadTargetError(""), "no file chosen");
}

TEST_F(FileBrowserTest, ASuggestedPathSplitsIntoTheDialogsDirectoryAndName) {
  SuggestedPath s = splitSuggestedPath("easel-tf.json", dir);
  EXPECT_EQ(s.directory, dir);
  EXPECT_EQ(s.name, "easel-tf.json");
  s = splitSuggestedPath(dir / "beta" / ".." / "dicom" / "shot.png", "/elsewhere");
  EXPECT_EQ(s.directory, dir / "dicom");
  EXPECT_EQ(s.name, "shot.png");
  s = splitSuggestedPath("beta", dir);  // a directory: no name
  EXPECT_EQ(s.directory, dir / "beta");
  EXPECT_EQ(s.name, "");
  s = splitSuggestedPath(dir.string() + "/beta/", "/elsewhere");
  EXPECT_EQ(s.directory, dir / "beta");
  EXPECT_EQ(s.name, "");
  s = splitSuggestedPath(dir / "gone" / "a.json", "/");  // the dialog names what it cannot list
  EXPECT_EQ(s.directory, dir / "gone");
  EXPECT_EQ(s.name, "a.json");
}

TEST(RecentFilesSeries, EntriesKeepTheirSeriesAndOldPlainEntriesStillRead) {
  const fs::path dir =
      fs::temp_directory_path() / ("easel-recent-series-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "recent.json") << R"({"version": 1, "recent": ["old.nii", "study"]})";
  {
    RecentFiles r(dir / "recent.json");
    ASSERT_EQ(r.entries().size(), 2u);
    EXPECT_EQ(r.entries()[0], (OpenRequest{"old.nii", ""}));
    EXPECT_EQ(r.add({"study", "1.2.3"}), "");  // another entry than the plain "study"
    EXPECT_EQ(r.add({"study", "1.2.4"}), "");
    EXPECT_EQ(r.add({"study", "1.2.3"}), "");
    ASSERT_EQ(r.entries().size(), 4u);
    EXPECT_EQ(r.entries()[0].label(), "study (series 1.2.3)");
  }
  std::stringstream text;
  text << std::ifstream(dir / "recent.json").rdbuf();
  // Entries without a series stay strings, so an older build still reads them.
  EXPECT_NE(text.str().find("\"old.nii\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"series\": \"1.2.4\""), std::string::npos) << text.str();
  RecentFiles again(dir / "recent.json");
  ASSERT_EQ(again.entries().size(), 4u);
  EXPECT_EQ(again.entries()[0], (OpenRequest{"study", "1.2.3"}));
  EXPECT_EQ(again.entries()[1], (OpenRequest{"study", "1.2.4"}));
  EXPECT_EQ(again.entries()[2], (OpenRequest{"old.nii", ""}));
  EXPECT_EQ(again.entries()[3], (OpenRequest{"study", ""}));
  std::ofstream(dir / "odd.json") << R"({"recent": [{"series": "1.2"}]})";
  std::string warning;
  RecentFiles odd(dir / "odd.json", &warning);
  EXPECT_TRUE(odd.entries().empty());
  EXPECT_NE(warning.find("odd.json: a recent entry is neither a path nor"), std::string::npos)
      << warning;
  fs::remove_all(dir);
}

TEST(EventScriptOpen, CarriesAnOptionalSeries) {
  const auto events = parseEventScript(R"([
    {"type": "open", "file": "study", "series": "1.2.840.1"},
    {"type": "open", "file": "phantom:sinus"}])",
                                       "/scripts/s.json");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].text, "/scripts/study");
  EXPECT_EQ(events[0].series, "1.2.840.1");
  EXPECT_EQ(events[1].series, "");
  EXPECT_NE(test::errorMessageOf([] {
              parseEventScript(R"([{"type": "open", "file": "d", "series": ""}])", "s.json");
            }).find("/0/series: must not be empty"),
            std::string::npos);
  EXPECT_NE(test::errorMessageOf([] {
              parseEventScript(R"([{"type": "open", "file": "d", "uid": "1"}])", "s.json");
            }).find("uid"),
            std::string::npos);
}

}  // namespace
}  // namespace easel
