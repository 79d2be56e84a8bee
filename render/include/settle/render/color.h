#pragma once
// Colours of the draw list: linear RGBA in [0, 1], and the palette every picture uses so that they read alike.
namespace settle::render {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  constexpr Color withAlpha(float alpha) const { return {r, g, b, alpha}; }
  constexpr bool operator==(const Color&) const = default;
};

/// One colour per kind of element. Contacts are warm and saturated, meshes muted, so the eye finds the contacts first.
namespace palette {
inline constexpr Color kBackground{0.97f, 0.97f, 0.98f, 1};
inline constexpr Color kObject{0.40f, 0.74f, 0.42f, 1};          // green
inline constexpr Color kGripper{0.78f, 0.66f, 0.52f, 1};         // tan, apart from object and area
inline constexpr Color kArea{0.62f, 0.68f, 0.76f, 1};            // blue-grey; the object shows through where hidden
inline constexpr Color kEdge{0.12f, 0.14f, 0.16f, 1};            // outlines and creases
inline constexpr Color kVertexFace{0.90f, 0.10f, 0.10f, 1};      // red
inline constexpr Color kFaceVertex{1.00f, 0.55f, 0.00f, 1};      // orange
inline constexpr Color kEdgeEdge{0.85f, 0.15f, 0.85f, 1};        // magenta
inline constexpr Color kSupport{1.00f, 0.86f, 0.10f, 0.65f};     // yellow, semi-transparent fill
inline constexpr Color kCom{0.10f, 0.25f, 0.85f, 1};             // blue
inline constexpr Color kComProjection{0.00f, 0.65f, 0.95f, 1};   // sky blue
inline constexpr Color kFailure{0.55f, 0.00f, 0.10f, 1};         // dark red
inline constexpr Color kTranslation{0.00f, 0.60f, 0.60f, 1};     // teal
inline constexpr Color kRotationAxis{0.50f, 0.20f, 0.90f, 1};    // violet
inline constexpr Color kGravity{0.20f, 0.20f, 0.22f, 1};         // near black
inline constexpr Color kFrictionCone{0.30f, 0.30f, 0.75f, 1};    // slate blue
inline constexpr Color kHighlight{0.05f, 0.85f, 0.95f, 1};       // cyan: the one point singled out (the viewer's)
inline constexpr Color kBefore{0.45f, 0.45f, 0.50f, 0.30f};      // faint grey: what moved, where the step began
inline constexpr Color kGrid{0.80f, 0.81f, 0.84f, 1};
inline constexpr Color kGridAxisX{0.90f, 0.55f, 0.55f, 1};
inline constexpr Color kGridAxisY{0.55f, 0.80f, 0.55f, 1};
inline constexpr Color kText{0.10f, 0.10f, 0.12f, 1};
}  // namespace palette

}  // namespace settle::render
