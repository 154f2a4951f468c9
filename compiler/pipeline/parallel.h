#pragma once
// Runs task(0) ... task(count - 1) on up to `jobs` threads (the calling thread is one of them).
// Tasks must write only their own results; an exception from any task is rethrown after all
// threads have joined (the lowest index's, so the outcome does not depend on timing).

#include <cstddef>
#include <functional>

namespace jcf::pipeline {

void runIndexed(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace jcf::pipeline
