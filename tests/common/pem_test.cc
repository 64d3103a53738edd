#include "text/pem.h"

#include <gtest/gtest.h>

namespace swingplate {
namespace {

TEST(PemTest, FindsBlocksByTheEndOfTheirLabel) {
  const char* cert = "junk\n-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n";
  EXPECT_TRUE(HasPemBlock(cert, "CERTIFICATE"));
  EXPECT_FALSE(HasPemBlock(cert, "PRIVATE KEY"));
  EXPECT_TRUE(HasPemBlock("-----BEGIN RSA PRIVATE KEY-----\n", "PRIVATE KEY"));
  EXPECT_TRUE(HasPemBlock("-----BEGIN PRIVATE KEY-----\n", "PRIVATE KEY"));
  EXPECT_TRUE(
      HasPemBlock("-----BEGIN PUBLIC KEY-----\n-----BEGIN EC PRIVATE KEY-----\n", "PRIVATE KEY"));
  EXPECT_FALSE(HasPemBlock("not a certificate\n", "CERTIFICATE"));
  EXPECT_FALSE(HasPemBlock("-----BEGIN CERTIFICATE", "CERTIFICATE"));
  EXPECT_FALSE(HasPemBlock("", "CERTIFICATE"));
}

}  // namespace
}  // namespace swingplate
