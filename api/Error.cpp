#include "api/Error.h"

#include <exception>
#include <new>
#include <string>

namespace volt::api {

void rethrowAsError() {
    try {
        throw;
    } catch (const volt::Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw volt::Error("out of memory: the job needs more than this machine could give it");
    } catch (const std::exception& e) {
        throw volt::Error(e.what());
    } catch (...) {
        throw volt::Error("an error Volt does not know");
    }
}

}  // namespace volt::api
