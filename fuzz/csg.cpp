// The .csg language: the bytes as a model file, parsed and evaluated (files it names are read
// from the scratch folder, which holds a small mesh and volume for it to name).
#include "csg/CsgVolume.h"
#include "csg/Evaluate.h"
#include "fuzz/Fixtures.h"
#include "fuzz/FuzzTarget.h"
#include "lang/Parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    volt::fuzz::writeFixtures();
    const auto path = volt::fuzz::writeInput("in.csg", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size), [&] {
        const volt::lang::Source src = volt::lang::loadSource(path.string());
        volt::csg::evaluate(volt::lang::parse(src), src);
    });
    return 0;
}
