// mode = "composite": transfer-function samples composited front to back
// (render/Compositing.h): transfer (render/SceneKinds.h readTransfer; by default a grey ramp to
// an opacity of 0.05 a voxel), shading ("none" or "gradient") and step (voxels).
#include "render/Compositing.h"
#include "render/SceneKinds.h"
#include "util/CpuPath.h"

namespace volt {

std::shared_ptr<const ObjectMaker> compositeMode(const KindTable& t) {
    CompositeSettings s;
    TransferChoice transfer = readTransfer(t);
    s.interpolation = t.common.interpolation;
    s.shaded = t.keys.choice("shading", "none", {"none", "gradient"}) == "gradient";
    s.stepVoxels = t.keys.number("step", s.stepVoxels);
    if (!(s.stepVoxels > 0.0)) t.keys.failKey("step", "step must be positive (voxels)");
    // Composited in vector lanes (Compositing::integratePacket), a volume's samples come from
    // its bricks' copies: there they pay up to a larger volume.
    const bool lanes = lanesPay() && !s.shaded && s.interpolation == Interpolation::Trilinear;
    const FieldNeeds needs{s.shaded, lanes ? Compositing::kLaneCopyBytes : BrickField::kCopyBytes};
    return seenVolumeMaker(std::move(transfer), needs, 0.05,
                           [s](const RenderVolume& v, TransferFunction transfer) {
                               CompositeSettings settings = s;
                               settings.transfer = std::move(transfer);
                               return std::make_unique<Compositing>(v.field, v.worldFromIndex,
                                                                    std::move(settings), v.volume.color);
                           });
}

}  // namespace volt
