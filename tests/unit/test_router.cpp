// The router's path templates: literal segments match themselves, a {...} segment any one
// non-empty segment (its value a path parameter); a known path with another method is a 405.
#include <gtest/gtest.h>

#include "server/router.hpp"

namespace {

using og::server::HttpRequest;
using og::server::HttpResponse;

og::server::Router routes() {
  og::server::Router r;
  const auto echo = [](const HttpRequest& req) {
    HttpResponse res;
    for (const auto& p : req.path_params) res.body += p + ";";
    return res;
  };
  r.add("GET", "/api/v1/jobs/{id}", echo);
  r.add("GET", "/api/v1/jobs/{id}/moments.sto", echo);
  r.add("POST", "/api/v1/jobs", echo);
  return r;
}

HttpResponse ask(const og::server::Router& r, const std::string& method, const std::string& path) {
  HttpRequest req;
  req.method = method;
  req.path = path;
  return r.dispatch(req);
}

TEST(Router, TemplateSegmentsBecomePathParameters) {
  const auto r = routes();
  EXPECT_EQ(ask(r, "GET", "/api/v1/jobs/abc").body, "abc;");
  EXPECT_EQ(ask(r, "GET", "/api/v1/jobs/a.b-c/moments.sto").body, "a.b-c;");
  EXPECT_EQ(ask(r, "HEAD", "/api/v1/jobs/abc").status, 200);
  EXPECT_EQ(r.route_of("/api/v1/jobs/abc/moments.sto"), "/api/v1/jobs/{id}/moments.sto");
}

TEST(Router, OtherPathsAreNotMatched) {
  const auto r = routes();
  for (const char* path : {"/api/v1/jobs/", "/api/v1/jobs/abc/", "/api/v1/jobs/abc/moments_sto",
                           "/api/v1/jobs//moments.sto", "/api/v1/jobs/a/b", "/api/v1/job/abc"})
    EXPECT_EQ(ask(r, "GET", path).status, 404) << path;
  EXPECT_EQ(r.route_of("/api/v1/nothing"), "other_api");
  EXPECT_EQ(r.route_of("/index.html"), "static");
}

TEST(Router, AKnownPathWithAnotherMethodIs405WithAllow) {
  const auto r = routes();
  const HttpResponse res = ask(r, "DELETE", "/api/v1/jobs");
  EXPECT_EQ(res.status, 405);
  EXPECT_EQ(res.headers.find("Allow")->second, "POST, OPTIONS");
  EXPECT_EQ(r.allowed_methods("/api/v1/jobs/x"), "GET, HEAD, OPTIONS");
}

}  // namespace
