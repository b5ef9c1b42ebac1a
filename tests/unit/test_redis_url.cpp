// --job-store's Redis URLs: host, port and database, and the malformed ones refused.
#include <gtest/gtest.h>

#include "server/redis_job_store.hpp"

using og::server::parse_redis_url;

TEST(RedisUrl, HostPortDb) {
  const auto a = parse_redis_url("redis://127.0.0.1:6380/3");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 6380);
  EXPECT_EQ(a->db, 3);
}

TEST(RedisUrl, Defaults) {
  const auto a = parse_redis_url("redis://redis");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "redis");
  EXPECT_EQ(a->port, 6379);
  EXPECT_EQ(a->db, 0);
}

TEST(RedisUrl, Malformed) {
  for (const char* bad :
       {"memory", "http://h:1", "redis://", "redis://:6379", "redis://h:0", "redis://h:70000",
        "redis://h:port", "redis://h:6379/16", "redis://h:6379/x", "redis://h:6379/"})
    EXPECT_FALSE(parse_redis_url(bad)) << bad;
}
