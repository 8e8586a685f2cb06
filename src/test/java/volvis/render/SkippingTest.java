package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TriangleWidget;
import volvis.tf.TransferFunction2D;
import volvis.volume.BlockBounds;
import volvis.volume.DataType;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/** Empty-space skipping is an optimisation only: two code paths, the same pixels. */
class SkippingTest {
    /** Sparse blobs in zero, on an odd grid with unequal spacing, so blocks are partial at the far faces. */
    private static Volume blobs() {
        int nx = 45;
        int ny = 38;
        int nz = 51;
        float[] v = new float[nx * ny * nz];
        Random rnd = new Random(11);
        for (int b = 0; b < 6; b++) {
            int cx = rnd.nextInt(nx);
            int cy = rnd.nextInt(ny);
            int cz = rnd.nextInt(nz);
            double rad = 2 + rnd.nextInt(6);
            for (int k = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    for (int i = 0; i < nx; i++) {
                        double d = Math.sqrt((i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz));
                        if (d < rad) {
                            v[i + nx * (j + ny * k)] += (float) (200 * (1 - d / rad) + 20 * rnd.nextFloat());
                        }
                    }
                }
            }
        }
        return new Volume("blobs", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 0.8, 1.3}, new double[] {-4, 2, 0}, v);
    }

    /** Transparent below {@code threshold}, a ramp above. */
    private static TransferFunction threshold(double threshold) {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(threshold, new TFColor(0.8, 0.4, 0.2, 0)),
                new ControlPoint(threshold + 30, new TFColor(0.9, 0.7, 0.5, 0.4)),
                new ControlPoint(255, new TFColor(1, 1, 1, 0.9))));
    }

    private static void assertSameImages(Scene scene, RenderSettings s, int w, int h) {
        double[][] views = {{0, 0}, {90, 0}, {0, 90}, {37, 21}, {180, -45}, {123, 64}, {270, 5}};
        try (RaycastRenderer skip = new RaycastRenderer(2); RaycastRenderer plain = new RaycastRenderer(2)) {
            plain.setSkipping(false);
            for (double[] view : views) {
                Camera cam = Camera.resetFor(scene.volume(), view[0], view[1], (double) w / h);
                RenderResult a = skip.render(scene, cam, w, h, s);
                RenderResult b = plain.render(scene, cam, w, h, s);
                assertArrayEquals(b.argb(), a.argb(), s.mode().label() + " at azimuth " + view[0] + ", elevation " + view[1]);
            }
        }
    }

    @Test
    void compositingWithSkippingGivesTheImageWithout() {
        Volume v = blobs();
        for (boolean shading : new boolean[] {false, true}) {
            for (Interpolation interp : Interpolation.values()) {
                Scene scene = RenderTestSupport.scene(v, threshold(60), true);
                RenderSettings s = RenderSettings.builder().shading(shading).interpolation(interp).step(0.37).build();
                assertSameImages(scene, s, 61, 47);
            }
        }
        Volume head = Phantoms.sheppLoganHead(64);
        Scene scene = RenderTestSupport.scene(head, TransferFunction.defaultFor(head), true);
        assertSameImages(scene, RenderSettings.builder().shading(true).jitter(1).build(), 64, 64);
        assertSameImages(scene, RenderSettings.builder().interactive(true).jump(3).build(), 64, 64);
    }

    @Test
    void the2DTransferFunctionWithSkippingGivesTheImageWithout() {
        Volume v = blobs();
        for (boolean shading : new boolean[] {false, true}) {
            for (Interpolation interp : Interpolation.values()) {
                Scene base = RenderTestSupport.scene(v, threshold(60), true);
                // one narrow widget on the blobs' boundaries and one wide, faint one
                Scene scene = new Scene(v, base.gradient(), base.transferFunction(), new TransferFunction2D(List.of(
                        new TriangleWidget(120, 0.4, 0.8, 1, 0.6, 0.3), new TriangleWidget(40, 1.5, 0.2, 0.3, 0.5, 1))));
                RenderSettings s = RenderSettings.builder().mode(RenderMode.TF2D).shading(shading)
                        .interpolation(interp).step(0.41).build();
                assertSameImages(scene, s, 61, 47);
            }
        }
        Volume head = Phantoms.sheppLoganHead(64);
        Scene scene = RenderTestSupport.scene(head, TransferFunction.defaultFor(head), true);
        assertSameImages(scene, RenderSettings.builder().mode(RenderMode.TF2D).shading(true).jitter(1).build(), 64, 64);
    }

    @Test
    void the2DTransferFunctionWithoutRoomForCellLevelsDrawsTheSameThroughItsBlocksBounds() {
        Volume v = blobs();
        Scene base = RenderTestSupport.scene(v, threshold(60), true);
        volvis.volume.GradientVolume tight = volvis.volume.GradientVolume.of(v);
        List<Long> asked = new ArrayList<>();
        assertNull(tight.cellLevels(bytes -> {
            asked.add(bytes);
            return "no room (the test's refusal)";
        }));
        assertEquals(List.of((long) v.nx() * v.ny() * v.nz()), asked, "a byte a voxel");
        assertNull(tight.cellLevels(), "refused once, not asked again");
        TransferFunction2D widgets = new TransferFunction2D(List.of(new TriangleWidget(120, 0.4, 0.8, 1, 0.6, 0.3),
                new TriangleWidget(40, 1.5, 0.2, 0.3, 0.5, 1)));
        Scene withLevels = new Scene(v, base.gradient(), base.transferFunction(), widgets);
        Scene without = new Scene(v, tight, base.transferFunction(), widgets);
        RenderSettings s = RenderSettings.builder().mode(RenderMode.TF2D).shading(true).step(0.41).build();
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (double[] view : new double[][] {{0, 0}, {37, 21}, {123, 64}}) {
                Camera cam = Camera.resetFor(v, view[0], view[1], 61.0 / 47);
                assertArrayEquals(r.render(withLevels, cam, 61, 47, s).argb(), r.render(without, cam, 61, 47, s).argb(),
                        "azimuth " + view[0] + ", elevation " + view[1]);
            }
        }
    }

    @Test
    void blockGradientBoundsHoldEveryInterpolatedMagnitude() {
        Volume v = blobs();
        volvis.volume.GradientVolume g = volvis.volume.GradientVolume.of(v);
        float[] bound = g.blockMaxMagnitude();
        BlockBounds bb = v.blockBounds();
        assertEquals(bb.blockCount(), bound.length);
        Random rnd = new Random(5);
        float[] d = new float[3];
        for (int n = 0; n < 20000; n++) {
            float x = rnd.nextFloat() * (v.nx() - 1);
            float y = rnd.nextFloat() * (v.ny() - 1);
            float z = rnd.nextFloat() * (v.nz() - 1);
            g.sampleTrilinearVoxel(x, y, z, d);
            int b = Math.min((int) x, v.nx() - 2) / 4 + bb.blocksX() * (Math.min((int) y, v.ny() - 2) / 4
                    + bb.blocksY() * (Math.min((int) z, v.nz() - 2) / 4));
            float m = (float) Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            assertTrue(m <= bound[b], "magnitude " + m + " above its block's bound " + bound[b]);
        }
    }

    @Test
    void isosurfacesWithSkippingGiveTheImageWithout() {
        Volume v = blobs();
        List<Isosurface> surfaces = List.of(new Isosurface(30, 0.2, 0.6, 1, 0.4), new Isosurface(110, 1, 0.7, 0.3, 0.7),
                new Isosurface(111, 1, 1, 1, 1));
        for (Interpolation interp : Interpolation.values()) {
            Scene scene = RenderTestSupport.scene(v, threshold(60), true);
            RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(surfaces).interpolation(interp).step(0.43).build();
            assertSameImages(scene, s, 61, 47);
            assertSameImages(scene, s.toBuilder().step(3.1).jitter(0.7).build(), 61, 47);
        }
        Volume head = Phantoms.sheppLoganHead(64);
        Scene scene = RenderTestSupport.scene(head, TransferFunction.defaultFor(head), true);
        assertSameImages(scene, RenderSettings.builder().mode(RenderMode.ISO).jitter(1).build(), 64, 64);
    }

    @Test
    void everyModeWithCroppingAndClippingGivesTheImageWithoutSkipping() {
        Volume v = blobs();
        Scene scene = RenderTestSupport.scene(v, threshold(60), true);
        for (RenderMode m : RenderMode.values()) {
            RenderSettings s = RenderSettings.builder().mode(m).shading(true).step(0.39).crop(new CropBox(0.15, 0.8, 0, 0.7, 0.3, 1))
                    .clip(new ClipPlane(true, 1, -1, 0.5, 4)).isosurfaces(List.of(new Isosurface(60, 1, 0.5, 0.2, 0.6))).build();
            assertSameImages(scene, s, 61, 47);
        }
    }

    @Test
    void mipWithSkippingGivesTheImageWithout() {
        Volume v = blobs();
        for (Interpolation interp : Interpolation.values()) {
            Scene scene = RenderTestSupport.scene(v, threshold(60), false);
            assertSameImages(scene, RenderSettings.builder().mode(RenderMode.MIP).interpolation(interp).step(0.45).build(), 61, 47);
        }
        Volume head = Phantoms.sheppLoganHead(64);
        Scene scene = RenderTestSupport.scene(head, TransferFunction.defaultFor(head), false);
        assertSameImages(scene, RenderSettings.builder().mode(RenderMode.MIP).colourMap(ColourMap.TRANSFER_FUNCTION).build(), 64, 64);
    }

    @Test
    void minipAndTheAverageWithSkippingGiveTheImageWithout() {
        Volume v = blobs();
        // dark blobs in a bright background: MinIP passes over boxes at or above its minimum
        float[] neg = v.values().clone();
        for (int i = 0; i < neg.length; i++) {
            neg[i] = 255 - neg[i];
        }
        Volume dark = new Volume("dark blobs", v.type(), v.grid(), neg);
        for (Interpolation interp : Interpolation.values()) {
            RenderSettings s = RenderSettings.builder().mode(RenderMode.MINIP).interpolation(interp).step(0.45).build();
            assertSameImages(RenderTestSupport.scene(dark, threshold(60), false), s, 61, 47);
            // the blobs lie in exact zeros, which the average passes over
            assertSameImages(RenderTestSupport.scene(v, threshold(60), false), s.toBuilder().mode(RenderMode.AVERAGE).build(), 61, 47);
        }
        Volume head = Phantoms.sheppLoganHead(64);
        assertSameImages(RenderTestSupport.scene(head, TransferFunction.defaultFor(head), false),
                RenderSettings.builder().mode(RenderMode.AVERAGE).jitter(1).build(), 64, 64);
    }

    @Test
    void everySampleLiesWithinItsBlocksBounds() {
        Volume v = blobs();
        BlockBounds bb = v.blockBounds();
        Random rnd = new Random(5);
        for (int n = 0; n < 200_000; n++) {
            float x = rnd.nextFloat() * (v.nx() - 1);
            float y = rnd.nextFloat() * (v.ny() - 1);
            float z = rnd.nextFloat() * (v.nz() - 1);
            int i = Math.min((int) x, v.nx() - 2) >> BlockBounds.SHIFT;
            int j = Math.min((int) y, v.ny() - 2) >> BlockBounds.SHIFT;
            int k = Math.min((int) z, v.nz() - 2) >> BlockBounds.SHIFT;
            int b = i + bb.blocksX() * (j + bb.blocksY() * k);
            for (float s : new float[] {v.sampleTrilinearVoxel(x, y, z), v.sampleNearestVoxel(x, y, z)}) {
                assertTrue(s >= bb.lower()[b] && s <= bb.upper()[b], "sample " + s + " at " + x + ", " + y + ", " + z);
            }
        }
    }

    @Test
    void eachPyramidLevelIsTheMaximumOfTheBlocksItCovers() {
        BlockBounds bb = blobs().blockBounds();
        int nx = bb.blocksX();
        int ny = bb.blocksY();
        int nz = bb.blocksZ();
        assertEquals(1, bb.upper(bb.levels() - 1).length, "the top level is one box");
        for (int l = 0; l < bb.levels(); l++) {
            float[] up = bb.upper(l);
            float[] expected = new float[up.length];
            java.util.Arrays.fill(expected, Float.NEGATIVE_INFINITY);
            for (int k = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    for (int i = 0; i < nx; i++) {
                        int c = (i >> l) + bb.levelBlocksX(l) * ((j >> l) + bb.levelBlocksY(l) * (k >> l));
                        expected[c] = Math.max(expected[c], bb.upper()[i + nx * (j + ny * k)]);
                    }
                }
            }
            assertArrayEquals(expected, up, "level " + l);
        }
    }

    @Test
    void clearanceIsTheChebyshevDistanceToTheNearestBlockOfTheOtherKind() {
        assertClearancesByBruteForce(blobs());
    }

    @Test
    void clearanceHoldsOverRowsOfWholeWords() {
        // 128 x 3 x 2 blocks: each row fills two 64-bit words exactly, so no bit of its last word lies past the grid;
        // bright voxels in the last blocks of rows, whose bits are the last of their words
        int nx = 4 * 128 + 1;
        assertClearancesByBruteForce(rowsOfBlocks(128, 31, new int[][] {{nx - 2, 5, 4}, {nx - 1, 4 * 3, 4 * 2}}));
    }

    @Test
    void clearanceHoldsOverRowsOfMoreBlocksThanAWordHasBits() {
        // 130 x 3 x 2 blocks: rows of three 64-bit words. Two bright voxels beside the words' boundaries, far from the
        // random ones, whose neighbours across the boundary learn their distance only across it: x = 253 lies in
        // block 63 alone (the last bit of a word), x = 513 in block 128 alone (the first bit of the third word)
        assertClearancesByBruteForce(rowsOfBlocks(130, 29, new int[][] {{253, 5, 4}, {513, 1, 1}}));
    }

    /**
     * A volume of {@code blocks} x 3 x 2 blocks of 0 with lone bright voxels, so that distances reach the cap: six
     * at random (from {@code seed}) in the first 37 blocks, and one at each {x, y, z} of {@code lit}.
     */
    private static Volume rowsOfBlocks(int blocks, long seed, int[][] lit) {
        int nx = 4 * blocks + 1;
        int ny = 4 * 3 + 1;
        int nz = 4 * 2 + 1;
        float[] f = new float[nx * ny * nz];
        Random rnd = new Random(seed);
        for (int n = 0; n < 6; n++) {
            f[rnd.nextInt(150) + nx * (rnd.nextInt(ny) + ny * rnd.nextInt(nz))] = 250;
        }
        for (int[] p : lit) {
            f[p[0] + nx * (p[1] + ny * p[2])] = 250;
        }
        return new Volume("rows", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
    }

    /** Checks {@link EmptyBlocks#clearance} of {@code v} under {@link #threshold}(60) against a brute-force distance. */
    private static void assertClearancesByBruteForce(Volume v) {
        TransferFunction tf = threshold(60);
        BlockBounds bb = v.blockBounds();
        TransferFunction.Table t = tf.table();
        EmptyBlocks e = EmptyBlocks.of(bb, t, t.opacityForStep(0.5));
        boolean[] opaque = new boolean[bb.blockCount()];
        for (int b = 0; b < opaque.length; b++) {
            // brute force: does any table entry in the block's range have opacity?
            for (int i = t.index(bb.lower()[b]); i <= t.index(bb.upper()[b]); i++) {
                opaque[b] |= t.a[i] > 0;
            }
        }
        assertClearancesByBruteForce(bb, opaque, e);
    }

    /** Two of Levoy's widgets over the blobs: a narrow opaque one at 120 and a wide faint one at 40. */
    private static TransferFunction2D.Packed twoWidgets() {
        return new TransferFunction2D(List.of(new TriangleWidget(120, 0.4, 0.8, 1, 0.6, 0.3),
                new TriangleWidget(40, 1.5, 0.2, 0.3, 0.5, 1))).pack();
    }

    /** Levoy's widgets' blocks: the 2D flags and clearances (blocks only, as a widget's drag has them) by brute force. */
    @Test
    void the2DClearancesAreTheChebyshevDistanceToTheNearestBlockOfTheOtherKind() {
        Volume v = blobs();
        volvis.volume.GradientVolume g = volvis.volume.GradientVolume.of(v);
        BlockBounds bb = v.blockBounds();
        TransferFunction2D.Packed widgets = twoWidgets();
        float[] gb = g.blockMaxMagnitude();
        boolean[] opaque = new boolean[bb.blockCount()];
        for (int b = 0; b < opaque.length; b++) {
            // a widget reaches values within r times the block's largest gradient magnitude of its base
            for (int w = 0; w < widgets.size(); w++) {
                float reach = widgets.radius[w] * gb[b];
                opaque[b] |= widgets.alpha[w] > 0 && widgets.base[w] + reach >= bb.lower()[b] && widgets.base[w] - reach <= bb.upper()[b];
            }
        }
        assertClearancesByBruteForce(bb, opaque, EmptyBlocks.of2D(bb, gb, widgets));
    }

    /** Checks {@code e}'s clearances against the Chebyshev distances between the blocks {@code opaque} marks and the others. */
    private static void assertClearancesByBruteForce(BlockBounds bb, boolean[] opaque, EmptyBlocks e) {
        int nx = bb.blocksX();
        int ny = bb.blocksY();
        int nz = bb.blocksZ();
        int empties = 0;
        for (boolean o : opaque) {
            empties += o ? 0 : 1;
        }
        assertTrue(empties > opaque.length / 10 && empties < opaque.length, "a mix of empty and non-empty blocks: " + empties);
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    int d = EmptyBlocks.MAX_CLEARANCE;
                    boolean self = opaque[i + nx * (j + ny * k)];
                    for (int c = 0; c < opaque.length; c++) {
                        // an empty block counts the distance to the nearest non-empty one, and vice versa
                        if (opaque[c] != self) {
                            int ci = c % nx;
                            int cj = (c / nx) % ny;
                            int ck = c / (nx * ny);
                            d = Math.min(d, Math.max(Math.abs(ci - i), Math.max(Math.abs(cj - j), Math.abs(ck - k))));
                        }
                    }
                    assertEquals(self ? -d : d, e.clearance[i + nx * (j + ny * k)], "block " + i + ", " + j + ", " + k);
                }
            }
        }
    }

    /**
     * The 2D function's cell masks pass over only samples no widget shows: every sample in a cell whose bit
     * is 0 classifies to opacity 0 at its interpolated gradient, on a volume where many cells of blocks that
     * are not empty are passed over; a block is empty exactly when none of its cells shows.
     */
    @Test
    void the2DCellMasksPassOverOnlySamplesNoWidgetShows() {
        Volume v = blobs();
        volvis.volume.GradientVolume g = volvis.volume.GradientVolume.of(v);
        BlockBounds bb = v.blockBounds();
        TransferFunction2D.Packed widgets = twoWidgets();
        EmptyBlocks e = EmptyBlocks.of2D(bb, g.blockMaxMagnitude(), widgets, v, g.cellLevels(), () -> false);
        EmptyBlocks blocksOnly = EmptyBlocks.of2D(bb, g.blockMaxMagnitude(), widgets);
        assertNull(blocksOnly.cells);
        for (int b = 0; b < bb.blockCount(); b++) {
            assertEquals(e.cells[b] == 0, e.clearance[b] > 0, "block " + b + ": empty exactly when no cell shows");
            assertTrue(blocksOnly.clearance[b] < 0 || e.clearance[b] > 0, "block " + b + ": empty by its bounds, empty still");
        }
        Random rnd = new Random(8);
        float[] d = new float[3];
        float[] rgba = new float[4];
        int passedOver = 0;
        int passedOverInOccupiedBlocks = 0;
        for (int n = 0; n < 200_000; n++) {
            float x = rnd.nextFloat() * (v.nx() - 1);
            float y = rnd.nextFloat() * (v.ny() - 1);
            float z = rnd.nextFloat() * (v.nz() - 1);
            int i = Math.min((int) x, v.nx() - 2);
            int j = Math.min((int) y, v.ny() - 2);
            int k = Math.min((int) z, v.nz() - 2);
            int b = (i >> 2) + bb.blocksX() * ((j >> 2) + bb.blocksY() * (k >> 2));
            if ((e.cells[b] >>> BlockBounds.cellBit(i, j, k) & 1L) != 0) {
                continue;
            }
            passedOver++;
            passedOverInOccupiedBlocks += blocksOnly.clearance[b] < 0 ? 1 : 0;
            float s = v.sampleTrilinearVoxel(x, y, z);
            g.sampleTrilinearVoxel(x, y, z, d);
            float m = (float) Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            assertEquals(0f, widgets.classify(s, m, rgba), "value " + s + ", magnitude " + m + " at " + x + ", " + y + ", " + z);
        }
        assertTrue(passedOverInOccupiedBlocks > 5000, "samples passed over in blocks their bounds keep: " + passedOverInOccupiedBlocks
                + " of " + passedOver);
    }

    /**
     * A full-quality 2D frame builds the cell masks and keeps them for the frames after it; an interactive frame
     * (a widget's drag) builds none, and one that finds masks for its widgets uses them.
     */
    @Test
    void fullQuality2DFramesBuildTheCellMasksAndInteractiveOnesReuseThem() {
        Volume v = blobs();
        Scene base = RenderTestSupport.scene(v, threshold(60), true);
        Scene scene = new Scene(v, base.gradient(), base.transferFunction(), new TransferFunction2D(List.of(
                new TriangleWidget(120, 0.4, 0.8, 1, 0.6, 0.3))));
        Camera cam = Camera.resetFor(v, 30, 20, 1);
        RenderSettings full = RenderSettings.builder().mode(RenderMode.TF2D).shading(true).build();
        RenderSettings interactive = full.toBuilder().interactive(true).jump(2).build();
        Frame drag = new Frame(scene, cam, interactive, 32, 32, true, null);
        assertNull(drag.emptyBlocks.cells, "an interactive frame builds no masks");
        Frame still = new Frame(scene, cam, full, 32, 32, true, drag.emptyBlocks);
        assertTrue(still.emptyBlocks != drag.emptyBlocks && still.emptyBlocks.cells != null, "a full frame builds them");
        assertTrue(new Frame(scene, cam, interactive, 32, 32, true, still.emptyBlocks).emptyBlocks == still.emptyBlocks,
                "an interactive frame reuses them");
        assertTrue(new Frame(scene, cam, full, 32, 32, true, still.emptyBlocks).emptyBlocks == still.emptyBlocks,
                "so does a full frame");
        // a frame superseded while it builds the masks stops; one that finds them builds nothing and is not stopped
        assertThrows(java.util.concurrent.CancellationException.class, () -> new Frame(scene, cam, full, 32, 32, true, drag.emptyBlocks, () -> true));
        assertTrue(new Frame(scene, cam, full, 32, 32, true, still.emptyBlocks, () -> true).emptyBlocks == still.emptyBlocks);
        RenderSettings nearest = full.toBuilder().interpolation(Interpolation.NEAREST).build();
        assertNull(new Frame(scene, cam, nearest, 32, 32, true, null).emptyBlocks.cells, "nearest samples use no masks");
    }
}
