// mode = "mip" and "minip": the largest (smallest) value along the ray (render/ExtremeProjection.h),
// its color and opacity by the transfer function (render/SceneKinds.h readTransfer), opaque by
// default.
#include "render/ExtremeProjection.h"
#include "render/SceneKinds.h"

namespace volt {
namespace {

std::shared_ptr<const ObjectMaker> extremeMode(const KindTable& t, ExtremeProjection::Extreme extreme) {
    return seenVolumeMaker(
        readTransfer(t), FieldNeeds{}, 1.0,
        [extreme, interpolation = t.common.interpolation](const RenderVolume& v, TransferFunction transfer) {
            return std::make_unique<ExtremeProjection>(v.field, v.worldFromIndex, extreme, interpolation,
                                                       std::move(transfer), v.volume.color);
        });
}

}  // namespace

std::shared_ptr<const ObjectMaker> mipMode(const KindTable& t) {
    return extremeMode(t, ExtremeProjection::Extreme::Maximum);
}

std::shared_ptr<const ObjectMaker> minipMode(const KindTable& t) {
    return extremeMode(t, ExtremeProjection::Extreme::Minimum);
}

}  // namespace volt
