// The contract every fuzz target checks: a hostile input may be refused with relievo::InputError (exit 2 in
// the tools), never anything else. Any other exception, a crash, a sanitizer report, a hang or a blow-up of
// memory (libFuzzer's -rss_limit_mb, -timeout) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <span>

#include "core/error.h"

namespace relievo::fuzz {

/// Runs `body` and aborts unless it returns or throws InputError.
template <typename Body>
void expect_only_input_errors(const char* target, Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory on an input that should have been refused first\n", target);
    std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected exception: %s\n", target, e.what());
    std::abort();
  }
}

}  // namespace relievo::fuzz
