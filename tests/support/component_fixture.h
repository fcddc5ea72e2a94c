// The common part of the fixtures that run a real sim_head and
// vergence_component per test process (tests/components: Components,
// RogueWriters).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/ports.h"
#include "support/test_domain.h"

namespace verge::testing {

class ComponentFixture : public ::testing::Test {
 protected:
  // The test process's DDS domain (also VERGE_DDS_DOMAIN, for its own
  // participants), a folder <temp>/<prefix>_<pid>, a task name and the
  // CAN-over-UDP buses of sim_head and the component (ports from the kernel).
  void SetUpProcesses(const std::string& prefix) {
    domain_ = TestDomain();
    const std::vector<uint16_t> ports = FreeUdpPorts(2);  // sim_head's, the component's
    dir_ = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    task_ = "vergence_" + std::to_string(::getpid());
    sim_bus_ = "udp:127.0.0.1:" + std::to_string(ports[0]) + ":" + std::to_string(ports[1]);
    comp_bus_ = "udp:127.0.0.1:" + std::to_string(ports[1]) + ":" + std::to_string(ports[0]);
    ::setenv("VERGE_DDS_DOMAIN", std::to_string(domain_).c_str(), 1);
  }

  int domain_ = 0;
  std::filesystem::path dir_;
  std::string task_, sim_bus_, comp_bus_;
};

}  // namespace verge::testing
