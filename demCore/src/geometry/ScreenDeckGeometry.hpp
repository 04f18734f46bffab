// A screen deck, generated: one or more flat panels in a row, each with its own inclination (a
// banana screen steepens at the feed end), perforated with square or slotted apertures of a given
// size and open area, with a thickness (the apertures' walls are as deep as the deck is thick).
//
// The deck runs downhill along +x from `origin` (the middle of the feed edge, on the top surface),
// across y over `width`; a panel's angle is its slope below the horizontal. Apertures sit on a
// regular grid of cells: a square one of side a in a cell of pitch a + w (w the bar between two),
// with w chosen so that the open area is the one asked for; a slot is a wide and s long (along
// the flow). Whole cells only: the panel's length and the deck's width are rounded to whole
// pitches (deckLayout() gives the realised values).
#pragma once

#include "mesh/StlFile.hpp"

#include <vector>

namespace dem {

struct ScreenPanel {
    double length = 0.1; ///< along its slope, m
    double angle = 15.0; ///< below the horizontal, degrees (downhill along +x)
};

struct ScreenDeckSpec {
    Vec3 origin = Vec3::Zero();
    double width = 0.1;
    std::vector<ScreenPanel> panels; ///< from the feed end; at least one
    bool slotted = false;
    double aperture = 0.005;  ///< square side, or slot width (across the flow), m
    double slotLength = 0.02; ///< slot length along the flow, m
    double openArea = 0.4;    ///< aperture area over deck area, (0, 0.9]
    double thickness = 0.0;   ///< 0: a single surface
};

struct DeckLayout {
    double bar = 0.0;         ///< width of the bars between apertures, m
    double pitchAlong = 0.0;  ///< cell size along the flow
    double pitchAcross = 0.0; ///< cell size across
    int cellsAcross = 0;
    std::vector<int> cellsAlong; ///< per panel
    double width = 0.0;          ///< realised deck width
    double openArea = 0.0;       ///< realised (aperture area over panel area)
};

DeckLayout deckLayout(const ScreenDeckSpec& s);
std::vector<Triangle> screenDeckTriangles(const ScreenDeckSpec& s);

} // namespace dem
