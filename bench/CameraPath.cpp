// Prints the camera of every frame of an animated scene file (render/SceneDocument.h) as POV-Ray
// arrays indexed by frame_number, so that POV-Ray flies the same path:
//   #declare Eyes = array[N] { <x, y, z>, ... };  #declare Looks = ...;  #declare Ups = ...;
// For bench/compare-animation.sh. Usage: volt_camera_path SCENE.toml
#include "render/SceneDocument.h"

#include <cstdio>
#include <exception>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: volt_camera_path SCENE.toml\n";
        return 2;
    }
    try {
        volt::SceneDocument doc(argv[1]);
        std::vector<volt::CameraDesc> cameras;
        for (int f = 0; f < doc.frames(); ++f) cameras.push_back(doc.frame(f).camera);
        auto print = [&](const char* name, auto member) {
            std::printf("#declare %s = array[%zu] {", name, cameras.size());
            for (std::size_t f = 0; f < cameras.size(); ++f) {
                const volt::Vec3 v = cameras[f].*member;
                std::printf("%s<%.9g, %.9g, %.9g>", f ? ", " : " ", v[0], v[1], v[2]);
            }
            std::printf(" };\n");
        };
        print("Eyes", &volt::CameraDesc::eye);
        print("Looks", &volt::CameraDesc::lookAt);
        print("Ups", &volt::CameraDesc::up);
    } catch (const std::exception& e) {
        std::cerr << "volt_camera_path: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
