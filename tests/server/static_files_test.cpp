// --web-root: the built web page served at /, next to the API.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "support/http_client.hpp"
#include "support/requests.hpp"
#include "support/test_server.hpp"

namespace heave::server::test {
namespace {

namespace fs = std::filesystem;

class StaticFiles : public ::testing::Test {
 protected:
  static fs::path make_root() {
    const fs::path root = fs::temp_directory_path() / ("heave_static_test_" + std::to_string(::getpid()));
    fs::create_directories(root / "assets");
    std::ofstream(root / "index.html") << "<!doctype html><title>heave</title>";
    std::ofstream(root / "assets" / "app.js") << "export const x = 1;\n" << std::string(4000, '/') << "\n";
    return root;
  }
  static TestServerOptions with_root(const fs::path& root) {
    TestServerOptions o;
    o.web_root = root.string();
    return o;
  }

  fs::path root = make_root();
  TestServer server{with_root(root)};
  HttpClient client{server.port()};

  void TearDown() override { fs::remove_all(root); }
};

TEST_F(StaticFiles, IndexIsServedAtTheRoot) {
  for (const char* path : {"/", "/index.html"}) {
    const HttpResult r = client.get(path);
    EXPECT_EQ(r.status, 200) << path;
    EXPECT_EQ(r.header("Content-Type"), "text/html") << path;
    EXPECT_EQ(r.body, "<!doctype html><title>heave</title>") << path;
    EXPECT_EQ(r.header("Cache-Control"), "no-cache");
  }
}

TEST_F(StaticFiles, ScriptsAreGzippedForBrowsersThatAlsoAcceptBrotli) {
  const HttpResult r = client.get("/assets/app.js", {{"Accept-Encoding", "gzip, deflate, br"}});
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.header("Content-Type"), "text/javascript");
  EXPECT_EQ(r.header("Content-Encoding"), "gzip");
  EXPECT_TRUE(r.body.starts_with("export const x = 1;"));
}

// Ranges stay what they are for: parts of a static file (the API ignores them).
TEST_F(StaticFiles, ARangeOfAFileIsAPartialContentAnswer) {
  const HttpResult r = client.get("/index.html", {{"Range", "bytes=0-8"}});
  EXPECT_EQ(r.status, 206);
  EXPECT_EQ(r.body, "<!doctype");
  EXPECT_TRUE(r.header("Content-Range").starts_with("bytes 0-8/"));
}

TEST_F(StaticFiles, MissingFilesAndEscapesAre404Problems) {
  for (const char* path : {"/missing.js", "/../etc/passwd", "/assets/../../x"}) {
    const HttpResult r = client.get(path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(r.header("Content-Type"), "application/problem+json") << path;
  }
}

// A symbolic link inside the web root that leads out of it is not followed; one that stays inside is.
TEST_F(StaticFiles, SymbolicLinksOutOfTheWebRootAre404) {
  const fs::path outside = fs::temp_directory_path() / ("heave_static_outside_" + std::to_string(::getpid()));
  fs::create_directories(outside);
  std::ofstream(outside / "secret.txt") << "not for clients";
  fs::create_symlink(outside / "secret.txt", root / "secret.txt");
  fs::create_directory_symlink(outside, root / "out");
  fs::create_symlink(root / "index.html", root / "home.html");
  for (const char* path : {"/secret.txt", "/out/secret.txt", "/out/"}) {
    const HttpResult r = client.get(path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(r.body.find("not for clients"), std::string::npos) << path;
  }
  EXPECT_EQ(client.get("/home.html").status, 200);
  fs::remove_all(outside);
}

// %00 decodes to a NUL that httplib would cut the file name at (serving index.html as a script);
// any control byte in the decoded path is a 400.
TEST_F(StaticFiles, AControlByteInThePathIsA400) {
  for (const char* path : {"/index.html%00.js", "/index.html%00", "/%01", "/assets/app.js%0a", "/api/v1/plan%7f"}) {
    const HttpResult r = client.get(path);
    EXPECT_EQ(r.status, 400) << path;
    EXPECT_EQ(r.header("Content-Type"), "application/problem+json") << path;
  }
  EXPECT_EQ(client.get("/index.html").status, 200);  // the connection still serves
}

TEST_F(StaticFiles, TheApiIsStillServedNextToTheFiles) {
  EXPECT_EQ(client.get("/api/v1/vehicles").status, 200);
  EXPECT_EQ(client.post("/api/v1/plan", plan_request().dump()).status, 200);
  EXPECT_EQ(client.post("/index.html", "{}").status, 404);
}

TEST_F(StaticFiles, CountedUnderOneStaticLabel) {
  client.get("/");
  client.get("/assets/app.js");
  const std::string scrape = client.get("/metrics").body;
  EXPECT_NE(scrape.find(R"(heave_http_requests_total{route="static",method="GET",status="200"} 2)"), std::string::npos) << scrape;
}

}  // namespace
}  // namespace heave::server::test
