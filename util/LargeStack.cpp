#include "util/LargeStack.h"

#include <pthread.h>

#include <stdexcept>

namespace volt {

namespace {
void* trampoline(void* work) {
    (*static_cast<const std::function<void()>*>(work))();
    return nullptr;
}
}  // namespace

void runOnLargeStack(std::size_t stackBytes, const std::function<void()>& work) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) throw std::runtime_error("cannot make a thread for the evaluator");
    pthread_t thread;
    const bool made =
        pthread_attr_setstacksize(&attr, stackBytes) == 0 &&
        pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&work)) == 0;
    pthread_attr_destroy(&attr);
    if (!made) throw std::runtime_error("cannot make a thread with a stack for the evaluator");
    pthread_join(thread, nullptr);
}

}  // namespace volt
