#pragma once
// The kinds of a scene's objects and lights, each a row of a registry: its name, the keys it
// takes and the function that reads them from its table and checks them (docs/scene-format.md).
// An [[object]] names its kind by `shape` (render/kinds/*Shape.cpp) or, with `volume`, by `mode`
// (render/kinds/*Mode.cpp); a [[light]] by `type` (render/kinds/LightKinds.cpp). SceneFile.cpp reads
// the keys every object has, then hands the table to its kind; a key left unread that another
// kind of the family takes is an error naming those kinds, any other an unknown key with a
// suggestion (TomlReader::finish).
//
// A new kind: its file, with a read function returning what it makes, and one row in its
// family's table (render/SceneKinds.cpp, or render/kinds/LightKinds.cpp for lights), where the
// function is declared. Its maker adds the object to the scene being built (render/SceneBuild.h).

#include "render/SceneBuild.h"
#include "render/SceneDesc.h"
#include "render/SeenVolume.h"
#include "render/TomlReader.h"
#include "render/TransferFunction.h"
#include "volume/Affine.h"
#include "volume/Volume.h"

#include <algorithm>
#include <array>
#include <optional>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace volt {

/// What an object's kind read from its keys; makes the object when the scene is built.
class ObjectMaker {
public:
    virtual ~ObjectMaker() = default;
    /// Adds the object to the build's scene; `desc` holds the keys every object has. Throws
    /// what only making it finds (a volume that cannot be read, a degenerate polygon).
    virtual void addTo(const BuildContext& build, const ObjectDesc& desc) const = 0;
};

/// A kind's table: its reader, the scene file's folder (against which paths resolve), and the
/// keys every object has, read before the kind's.
struct KindTable {
    TomlReader& keys;
    const std::filesystem::path& folder;
    const ObjectDesc& common;
};

/// A kind's name and the keys it takes (beyond those of every object of its family).
struct KindName {
    const char* name;
    std::vector<std::string> keys;
};

struct ObjectKind : KindName {
    std::shared_ptr<const ObjectMaker> (*read)(const KindTable& table);
};
struct LightKind : KindName {
    Light (*read)(TomlReader& keys);
};

/// `shape = ...` and, for volumes, `mode = ...`: the first of each is its family's default.
const std::vector<ObjectKind>& shapeKinds();
const std::vector<ObjectKind>& volumeModes();
/// `type = ...` of a [[light]].
const std::vector<LightKind>& lightKinds();

/// The kind that `family` names (the first kind where the key is absent); an error listing them
/// for any other name.
template <typename Kind>
const Kind& chooseKind(TomlReader& keys, const char* family, const std::vector<Kind>& kinds);

/// The first key left unread that another kind of the family takes: an error at its value,
/// "'KEY' is for FAMILY = "NAME"" (or "NAME", "NAME" or "NAME").
template <typename Kind>
void refuseOtherKindsKeys(TomlReader& keys, const char* family, const std::vector<Kind>& kinds);

// For the kinds' files:

/// The file that `key` names, resolved against the scene file's folder; an error at the key's
/// value where it is not a regular file ("KEY file '...' does not exist").
std::filesystem::path existingFile(const KindTable& table, const char* key);

/// Where an object's own frame lies in the world: its scale, then rotation, then translation.
Affine worldFromObject(const TransformDesc& t);

/// A shape's maker: `make` builds its object from the transform; the material and the rest of
/// what every object has are set on it, and it is added to the scene.
std::shared_ptr<const ObjectMaker> shapeMaker(
    std::function<std::unique_ptr<Object>(const Affine& worldFromObject)> make);

/// What `transfer` asks for: its points (`[[value, r, g, b, alpha], ...]` or the path of a file
/// of such lines, render/TransferFunction.h), or a named color map `{ map = "viridis", range =
/// [lo, hi], opacity = [a0, a1] }` whose range, where not given, is the volume's value range, and
/// may be given as percentiles of its values (range = ["1%", "99%"]);
/// where the key is absent, the grey map.
struct TransferChoice {
    TransferFunction points;  ///< given points; empty: made from the map once the volume is open
    std::string map = "grey";
    std::optional<std::array<double, 2>> range, opacity;
    bool rangeInPercent = false;  ///< range = ["1%", "99%"]: percentiles of the volume's values
};
TransferChoice readTransfer(const KindTable& table);
/// A volume seen through (render/SeenVolume.h), built from its opened volume and its transfer
/// function: the table's points, or its map over its range or the volume's value range, its
/// opacity rising from 0 to `defaultAlpha` unless given. Name, effects and clip planes are set.
using SeenVolumeFactory =
    std::function<std::unique_ptr<SeenVolume>(const RenderVolume& volume, TransferFunction transfer)>;
std::shared_ptr<const ObjectMaker> seenVolumeMaker(TransferChoice transfer, FieldNeeds needs,
                                                   double defaultAlpha, SeenVolumeFactory make);

template <typename Kind>
const Kind& chooseKind(TomlReader& keys, const char* family, const std::vector<Kind>& kinds) {
    std::vector<std::string> names;
    for (const Kind& k : kinds) names.push_back(k.name);
    const std::string name = keys.choice(family, names[0], names);
    return kinds[std::find(names.begin(), names.end(), name) - names.begin()];
}

template <typename Kind>
void refuseOtherKindsKeys(TomlReader& keys, const char* family, const std::vector<Kind>& kinds) {
    for (const std::string& key : keys.unread()) {
        std::vector<std::string> takers;
        for (const Kind& k : kinds)
            for (const std::string& own : k.keys)
                if (own == key) takers.push_back(std::string("\"") + k.name + "\"");
        if (takers.empty()) continue;
        std::string list = takers[0];
        for (std::size_t i = 1; i < takers.size(); ++i)
            list += (i + 1 == takers.size() ? " or " : ", ") + takers[i];
        keys.fail(*keys.node(key.c_str()), "'" + key + "' is for " + family + " = " + list);
    }
}

}  // namespace volt
