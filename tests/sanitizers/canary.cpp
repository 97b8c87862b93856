// One deliberate bug per argument, so the sanitizer build shows that a report fails a test
// (tests/sanitizers/canary_test.sh). The bugs depend on run-time values, so that neither the
// compiler's warnings nor its optimiser see them.
#include <climits>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

char* volatile leak_sink = nullptr;
int shared_counter = 0;

}  // namespace

int main(int argc, char** argv) {
  const std::string bug = argc > 1 ? argv[1] : "";
  const int number = argc > 2 ? std::atoi(argv[2]) : 0;
  if (bug == "address") {
    // A size known only at run time, so that UBSan's object-size check leaves this to ASan.
    int* values = new int[static_cast<size_t>(number)]{};
    values[number] = 1;  // one past the end
    const int first = values[0];
    delete[] values;
    return first;
  }
  if (bug == "undefined") {
    int big = INT_MAX;
    big += number;  // 1: signed overflow
    return big > 0 ? 0 : 1;
  }
  if (bug == "race") {
    std::thread first([] { ++shared_counter; });
    std::thread second([] { ++shared_counter; });  // unsynchronised: a data race
    first.join();
    second.join();
    return shared_counter == 2 ? 0 : 1;
  }
  if (bug == "leak") {
    leak_sink = new char[64];
    leak_sink = nullptr;
    return 0;
  }
  return 0;
}
