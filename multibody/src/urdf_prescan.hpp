#pragma once
// A scan of URDF text run before any XML parser sees it: TinyXML recurses once per nesting
// level without a limit of its own, and parsing megabytes twice (pemo's checks, then urdfdom)
// is slow, so absurd shapes are refused here in one cheap pass.

#include <string>

namespace pemo::multibody::detail {

/// Throws pemo::ModelError "<source>: line N: ..." at the first element that nests deeper than
/// kMaxUrdfNesting, or at the first `<link>` child of the top element beyond kMaxUrdfLinks.
/// Comments, CDATA, processing instructions, declarations and quoted attribute values are
/// skipped; malformed text is left for the parser to report.
void prescanUrdf(const std::string& xml, const std::string& source);

}  // namespace pemo::multibody::detail
