# Draws every particle of a DEMFoam snapshot series as its true shape (ParaView, pvpython or
# pvbatch): a Tensor Glyph of a Superquadric source, placed, turned and stretched by each
# particle's shapeTensor = R diag(a, b, c) R^T. One roundness serves all glyphs (2/m).
#
#   pvbatch tools/paraview/superquadricGlyphs.py CASE/particles/particles.xdmf [m] [out.png]
#
# In the ParaView GUI the same settings: Filters > Tensor Glyph, Tensors = shapeTensor,
# Glyph Type = Superquadric (Toroidal off, Size 1, Scale 1 1 1, Theta/Phi Roundness 2/m),
# Scale Factor 1, Extract Eigenvalues on.
import sys

from paraview.simple import (GetActiveViewOrCreate, Render, ResetCamera, SaveScreenshot, Show,
                             TensorGlyph, XDMFReader)


def shape_glyphs(source, m):
    tg = TensorGlyph(Input=source, GlyphType='Superquadric')
    tg.Tensors = ['POINTS', 'shapeTensor']
    tg.ScaleFactor = 1.0
    tg.ExtractEigenvalues = 1
    tg.GlyphType.Toroidal = 0
    tg.GlyphType.Size = 1.0
    tg.GlyphType.Scale = [1.0, 1.0, 1.0]
    tg.GlyphType.ThetaRoundness = 2.0 / m
    tg.GlyphType.PhiRoundness = 2.0 / m
    tg.GlyphType.ThetaResolution = 24
    tg.GlyphType.PhiResolution = 24
    return tg


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__ if __doc__ else 'usage: superquadricGlyphs.py particles.xdmf [m] [out.png]')
    m = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
    glyphs = shape_glyphs(XDMFReader(FileNames=[sys.argv[1]]), m)
    view = GetActiveViewOrCreate('RenderView')
    Show(glyphs, view)
    ResetCamera(view)
    Render(view)
    if len(sys.argv) > 3:
        SaveScreenshot(sys.argv[3], view, ImageResolution=[1200, 900])
