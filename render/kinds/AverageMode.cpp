// mode = "average": the mean value along the ray (render/AverageProjection.h), its color and
// opacity by the transfer function (render/SceneKinds.h readTransfer), opaque by default.
#include "render/AverageProjection.h"
#include "render/SceneKinds.h"

namespace volt {

std::shared_ptr<const ObjectMaker> averageMode(const KindTable& t) {
    return seenVolumeMaker(
        readTransfer(t), FieldNeeds{}, 1.0,
        [interpolation = t.common.interpolation](const RenderVolume& v, TransferFunction transfer) {
            return std::make_unique<AverageProjection>(v.field, v.worldFromIndex, interpolation,
                                                       std::move(transfer));
        });
}

}  // namespace volt
