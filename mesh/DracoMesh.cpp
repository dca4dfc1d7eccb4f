#include "mesh/DracoMesh.h"

#include <draco/compression/decode.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace volt {

namespace {

// Every point's value of one attribute, as n floats each.
template <int N>
std::vector<std::array<float, N>> values(const draco::Mesh& mesh, int id, const char* what) {
    const draco::PointAttribute* a =
        id >= 0 ? mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(id)) : nullptr;
    if (!a)
        throw std::runtime_error(std::string("the Draco data has no ") + what + " attribute " +
                                 std::to_string(id));
    std::vector<std::array<float, N>> out(mesh.num_points());
    for (draco::PointIndex p(0); p < mesh.num_points(); ++p) {
        std::array<float, N>& v = out[p.value()];
        v.fill(N == 4 ? 1.0f : 0.0f);
        if (!a->ConvertValue<float>(a->mapped_index(p),
                                    static_cast<std::int8_t>(std::min<int>(N, a->num_components())),
                                    v.data()))
            throw std::runtime_error(std::string("the Draco data's ") + what +
                                     " attribute cannot be read as numbers");
        if (!std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); }))
            throw std::runtime_error(std::string("the Draco data's ") + what +
                                     " attribute holds a value that is not a finite number");
    }
    return out;
}

}  // namespace

DracoMesh decodeDraco(const unsigned char* bytes, std::size_t size, const DracoIds& ids) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), size);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok())
        throw std::runtime_error("the Draco data cannot be decoded (" + decoded.status().error_msg_string() +
                                 ")");
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    DracoMesh out;
    out.positions = values<3>(*mesh, ids.position, "POSITION");
    out.corners.reserve(std::size_t(mesh->num_faces()) * 3);
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
        for (int k = 0; k < 3; ++k) out.corners.push_back(mesh->face(f)[k].value());
    if (ids.uv >= 0)
        for (const auto& t : values<2>(*mesh, ids.uv, "TEXCOORD")) out.uvs.emplace_back(t[0], t[1]);
    if (ids.color >= 0)
        for (const auto& c : values<4>(*mesh, ids.color, "COLOR_0"))
            out.colors.emplace_back(c[0], c[1], c[2]);
    return out;
}

}  // namespace volt
