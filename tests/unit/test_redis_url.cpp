// --job-store's Redis URLs: host, port and database (with their defaults), and the malformed ones
// refused.
#include <gtest/gtest.h>

#include "server/redis_job_store.hpp"

using og::server::parse_redis_url;

TEST(RedisUrl, HostPortDbAndDefaults) {
  struct Case {
    const char* url;
    const char* host;
    int port, db;
  };
  for (const Case& c : {Case{"redis://127.0.0.1:6380/3", "127.0.0.1", 6380, 3},
                        Case{"redis://redis", "redis", 6379, 0},
                        Case{"redis://orthogait-redis/15", "orthogait-redis", 6379, 15}}) {
    const auto a = parse_redis_url(c.url);
    ASSERT_TRUE(a) << c.url;
    EXPECT_EQ(a->host, c.host) << c.url;
    EXPECT_EQ(a->port, c.port) << c.url;
    EXPECT_EQ(a->db, c.db) << c.url;
  }
}

TEST(RedisUrl, Malformed) {
  for (const char* bad :
       {"memory", "http://h:1", "redis://", "redis://:6379", "redis://h:0", "redis://h:70000",
        "redis://h:port", "redis://h:6379/16", "redis://h:6379/x", "redis://h:6379/"})
    EXPECT_FALSE(parse_redis_url(bad)) << bad;
}
