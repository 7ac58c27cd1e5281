// UDP socket on the loopback interface: ephemeral port, datagram round trip, oversized
// datagrams seen through MSG_TRUNC, poll with nothing to read, endpoint parsing and errors.
#include "ehsa/hil/udp_socket.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

using ehsa::hil::Endpoint;
using ehsa::hil::UdpSocket;

TEST(UdpSocketTest, BindsAnEphemeralLoopbackPortAndReportsIt) {
  UdpSocket s;
  EXPECT_NE(s.local_port(), 0);
  EXPECT_EQ(s.local().address, 0x7F000001u);
}

TEST(UdpSocketTest, CarriesADatagramAndNamesItsSender) {
  UdpSocket a, b;
  const std::uint8_t msg[] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(a.send_to(msg, sizeof msg, b.local()));
  std::uint8_t buf[16] = {};
  // Loopback delivery is immediate; the generous timeout only bounds a broken kernel.
  const auto d = b.receive(buf, sizeof buf, 5000);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->size, sizeof msg);
  EXPECT_FALSE(d->truncated);
  EXPECT_EQ(d->from, a.local());
  for (std::size_t i = 0; i < sizeof msg; ++i) EXPECT_EQ(buf[i], msg[i]);
}

TEST(UdpSocketTest, ReportsTheFullSizeOfADatagramLargerThanTheBuffer) {
  UdpSocket a, b;
  std::vector<std::uint8_t> big(1000, 0xAB);
  ASSERT_TRUE(a.send_to(big.data(), big.size(), b.local()));
  std::uint8_t buf[100];
  const auto d = b.receive(buf, sizeof buf, 5000);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->size, 1000u);
  EXPECT_TRUE(d->truncated);
}

TEST(UdpSocketTest, ReturnsNothingWhenNoDatagramIsQueued) {
  UdpSocket s;
  std::uint8_t buf[8];
  EXPECT_FALSE(s.receive(buf, sizeof buf, 0).has_value());
  EXPECT_FALSE(s.receive(buf, sizeof buf, 1).has_value());
}

TEST(UdpSocketTest, RefusesToBindAPortInUseNamingTheCallAndErrno) {
  UdpSocket a;
  try {
    UdpSocket b(a.local());
    FAIL() << "second bind to the same port succeeded";
  } catch (const ehsa::hil::UdpError& e) {
    EXPECT_NE(std::string(e.what()).find("bind 127.0.0.1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("errno"), std::string::npos) << e.what();
    EXPECT_GT(e.error_number(), 0);
  }
}

TEST(UdpSocketTest, MovedFromSocketGivesUpItsDescriptor) {
  UdpSocket a;
  const auto port = a.local_port();
  UdpSocket b(std::move(a));
  EXPECT_EQ(b.local_port(), port);
  UdpSocket c;
  const std::uint8_t x = 42;
  ASSERT_TRUE(c.send_to(&x, 1, b.local()));
  std::uint8_t buf[4];
  EXPECT_TRUE(b.receive(buf, sizeof buf, 5000).has_value());
}

TEST(EndpointTest, ParsesDottedQuadsAndLocalhost) {
  const Endpoint e = ehsa::hil::parse_endpoint("127.0.0.1:47800");
  EXPECT_EQ(e.address, 0x7F000001u);
  EXPECT_EQ(e.port, 47800);
  EXPECT_EQ(e.to_string(), "127.0.0.1:47800");
  EXPECT_EQ(ehsa::hil::parse_endpoint("localhost:1").address, 0x7F000001u);
}

TEST(EndpointTest, RejectsMalformedText) {
  for (const char* bad : {"", "127.0.0.1", "127.0.0.1:", ":80", "127.0.0.1:65536",
                          "127.0.0.1:8o", "300.0.0.1:80", "example.com:80"}) {
    EXPECT_THROW((void)ehsa::hil::parse_endpoint(bad), ehsa::hil::UdpError) << bad;
  }
}

}  // namespace
