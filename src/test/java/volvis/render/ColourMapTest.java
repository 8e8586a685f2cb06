package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The colour maps against their published values, and what the colour-mapped modes make of them. */
class ColourMapTest {
    /** Within a third of an 8-bit level: the tables keep these entries exactly. */
    private static final double EXACT = 0.0015;
    /** A published entry between two kept ones: within one level (the interpolation error is below 0.7). */
    private static final double BETWEEN = 1 / 255.0;

    private static void assertColour(double[] expected, double[] got, double tol, String what) {
        for (int c = 0; c < 3; c++) {
            assertEquals(expected[c], got[c], tol, what + " channel " + c);
        }
    }

    @Test
    void endpointsAndMidpointsAreThePublishedValues() {
        // matplotlib's viridis and magma: entries 0, 255 and (127 + 128) / 2 at t = 0.5
        assertColour(new double[] {0.267004, 0.004874, 0.329415}, ColourMap.VIRIDIS.rgb(0), EXACT, "viridis 0");
        assertColour(new double[] {0.993248, 0.906157, 0.143936}, ColourMap.VIRIDIS.rgb(1), EXACT, "viridis 1");
        assertColour(new double[] {(0.128729 + 0.127568) / 2, (0.563265 + 0.566949) / 2, (0.551229 + 0.550556) / 2},
                ColourMap.VIRIDIS.rgb(0.5), BETWEEN, "viridis 0.5");
        assertColour(new double[] {0.001462, 0.000466, 0.013866}, ColourMap.MAGMA.rgb(0), EXACT, "magma 0");
        assertColour(new double[] {0.987053, 0.991438, 0.749504}, ColourMap.MAGMA.rgb(1), EXACT, "magma 1");
        assertColour(new double[] {(0.709962 + 0.716387) / 2, (0.212797 + 0.214982) / 2, (0.477201 + 0.475290) / 2},
                ColourMap.MAGMA.rgb(0.5), BETWEEN, "magma 0.5");
        // ParaView's Cool to Warm: its three control points, and Moreland's table at a quarter, (98, 130, 234)/255 at 4/32
        assertColour(new double[] {59 / 255.0, 76 / 255.0, 192 / 255.0}, ColourMap.COOL_WARM.rgb(0), EXACT, "cool-warm 0");
        assertColour(new double[] {0.865003, 0.865003, 0.865003}, ColourMap.COOL_WARM.rgb(0.5), EXACT, "cool-warm 0.5");
        assertColour(new double[] {180 / 255.0, 4 / 255.0, 38 / 255.0}, ColourMap.COOL_WARM.rgb(1), EXACT, "cool-warm 1");
        assertColour(new double[] {98 / 255.0, 130 / 255.0, 234 / 255.0}, ColourMap.COOL_WARM.rgb(4 / 32.0), 1.5 / 255, "cool-warm 1/8");
        assertColour(new double[] {0, 0, 0}, ColourMap.GREY.rgb(0), 0, "grey 0");
        assertColour(new double[] {0.5, 0.5, 0.5}, ColourMap.GREY.rgb(0.5), 0, "grey 0.5");
        assertColour(new double[] {1, 1, 1}, ColourMap.GREY.rgb(1), 0, "grey 1");
    }

    @Test
    void thePackedColourIsTheInterpolatedOneClampedToTheMap() {
        for (ColourMap m : ColourMap.values()) {
            if (!m.tabulated()) {
                continue;
            }
            for (int i = 0; i <= 100; i++) {
                float t = i / 100f;
                double[] c = m.rgb(t);
                assertEquals(Pixels.argb((float) c[0], (float) c[1], (float) c[2]), m.argb(t), m + " at " + t);
            }
            assertEquals(m.argb(0), m.argb(-3), m + " below 0 is the bottom");
            assertEquals(m.argb(1), m.argb(7), m + " above 1 is the top");
        }
        assertEquals(ColourMap.VIRIDIS, ColourMap.fromLabel(" Viridis "));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ColourMap.fromLabel("jet"));
        assertEquals("unknown colour map 'jet' (grey, viridis, magma, cool-warm, tf)", e.getMessage());
        assertFalse(ColourMap.GREY.legendByDefault());
        assertFalse(ColourMap.TRANSFER_FUNCTION.legendByDefault());
        assertTrue(ColourMap.VIRIDIS.legendByDefault() && ColourMap.MAGMA.legendByDefault() && ColourMap.COOL_WARM.legendByDefault());
    }

    /** Values 10 + 2 i along x, the same on every row and slice: a linear ramp. */
    private static Volume ramp() {
        int n = 41;
        float[] v = new float[n * n * 9];
        for (int p = 0; p < v.length; p++) {
            v[p] = 10 + 2 * (p % n);
        }
        return new Volume("ramp", DataType.FLOAT, new int[] {n, n, 9}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    private static final Volume RAMP = ramp();
    private static final int SIZE = 81;
    /** Looking down z at the ramp: the slicer's axial plane through its middle. */
    private static final Camera DOWN_Z = Camera.resetFor(RAMP, 0, 0, 1);

    private static RenderResult renderRamp(RenderMode m, ColourMap map) {
        return renderRamp(m, map, new ColourWindow(RAMP.min(), RAMP.max()));
    }

    private static RenderResult renderRamp(RenderMode m, ColourMap map, ColourWindow w) {
        Scene scene = RenderTestSupport.scene(RAMP, TransferFunction.greyRamp(0, 100), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            return r.render(scene, DOWN_Z, SIZE, SIZE, RenderSettings.builder().mode(m).colourMap(map).window(w)
                    .interpolation(Interpolation.NEAREST).slice(new Slice(Slice.Axis.Z, 0.5)).build());
        }
    }

    @Test
    void aRampThroughViridisGivesTheMapsColoursInOrderInEveryColourMappedMode() {
        int y = SIZE / 2;
        for (RenderMode m : RenderMode.values()) {
            if (!m.usesColourMap()) {
                continue;
            }
            RenderResult img = renderRamp(m, ColourMap.VIRIDIS);
            int previousGreen = -1;
            int inside = 0;
            for (int x = 0; x < SIZE; x++) {
                // the voxel column this pixel sees where it crosses the middle slice
                double[] dir = new double[3];
                DOWN_Z.rayDirection(x, y, SIZE, SIZE, dir);
                double t = (4 - DOWN_Z.eye()[2]) / dir[2];
                double vx = DOWN_Z.eye()[0] + t * dir[0];
                if (vx < 1 || vx > RAMP.nx() - 2) {
                    continue;
                }
                // viridis' green rises over the whole map: the ramp's rise must show as a rising green
                int green = Pixels.green(img.pixel(x, y));
                assertTrue(green >= previousGreen, m.label() + ": viridis' green falls at x = " + x);
                previousGreen = green;
                inside++;
            }
            assertTrue(inside > 30, m.label() + ": pixels over the ramp " + inside);
            // both ends of the map appear: the ramp spans the volume's range
            int first = img.pixel(SIZE / 2 - 20, y);
            int last = img.pixel(SIZE / 2 + 20, y);
            assertTrue(Pixels.blue(first) > Pixels.green(first), m.label() + ": the low end is viridis' violet");
            assertTrue(Pixels.green(last) > Pixels.blue(last) && Pixels.red(last) > Pixels.blue(last),
                    m.label() + ": the high end is viridis' yellow-green");
        }
    }

    @Test
    void eachMapColoursTheSlicerByValueOverTheVolumesRange() {
        for (ColourMap map : ColourMap.values()) {
            if (!map.tabulated()) {
                continue;
            }
            RenderResult img = renderRamp(RenderMode.SLICER, map);
            // the pixel over voxel column i shows the map at (10 + 2 i − 10) / 80 = i / 40
            for (int i : new int[] {3, 20, 37}) {
                double[] p = DOWN_Z.project(new double[] {i, 20, 4}, SIZE, SIZE);
                int px = img.pixel((int) p[0], (int) p[1]);
                int want = map.argb(i / 40f);
                assertArrayEquals(new int[] {Pixels.red(want), Pixels.green(want), Pixels.blue(want)},
                        new int[] {Pixels.red(px), Pixels.green(px), Pixels.blue(px)}, map + " over column " + i);
            }
        }
    }

    /**
     * Without a window of its own the slicer spans the values of interest (the 1D default's percentiles: a background spike
     * and a few bright voxels outside), the other colour-mapped modes the whole range; a window given holds in every mode.
     */
    @Test
    void theSlicersWindowSpansTheValuesOfInterestAndAWindowGivenHoldsInEveryMode() {
        // a scan: 60 % background at 0, tissue spread over 100..300, a few voxels of metal at 3000
        int n = 40;
        float[] values = new float[n * n * n];
        java.util.Random random = new java.util.Random(5);
        for (int p = 0; p < values.length; p++) {
            double u = random.nextDouble();
            values[p] = u < 0.6 ? 0 : u < 0.999 ? (float) (100 + 200 * random.nextDouble()) : 3000;
        }
        Volume scan = new Volume("scan", DataType.SHORT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
        RenderSettings slicer = RenderSettings.builder().mode(RenderMode.SLICER).build();
        float[] w = ColourMap.window(scan, slicer);
        double[] interest = volvis.tf.DefaultTransferFunctions.interestingRange(scan.histogram());
        assertArrayEquals(new float[] {(float) interest[0], (float) interest[1]}, w);
        assertTrue(w[0] > 90 && w[0] < 120 && w[1] > 280 && w[1] < 320, "the tissue's values, not the background or the metal: " + w[0] + ", " + w[1]);
        for (RenderMode m : RenderMode.values()) {
            if (m.usesColourMap() && m != RenderMode.SLICER) {
                assertArrayEquals(new float[] {0, 3000}, ColourMap.window(scan, slicer.toBuilder().mode(m).build()), m + ": the whole range");
            }
            RenderSettings given = slicer.toBuilder().mode(m).window(new ColourWindow(-160, 240)).build();
            assertArrayEquals(new float[] {-160, 240}, ColourMap.window(scan, given), m + ": the window given");
        }
        // a constant volume keeps the rule of the whole range: its one value at the top, at any magnitude
        for (float c : new float[] {7, 1e30f}) {
            assertArrayEquals(ColourMap.window(RenderTestSupport.constant(4, c)), ColourMap.window(RenderTestSupport.constant(4, c), slicer), "" + c);
        }
        // two ends a float cannot tell apart are still a window: a step at the low end
        assertArrayEquals(new float[] {1, Math.nextUp(1f)}, ColourMap.window(scan, slicer.toBuilder().window(new ColourWindow(1, 1 + 1e-12)).build()));
    }

    /** A window given maps its ends to the map's ends, clamps outside it and is linear inside, in the slicer and in MIP. */
    @Test
    void aWindowGivenMapsItsEndsAndClampsOutsideThem() {
        for (RenderMode m : new RenderMode[] {RenderMode.SLICER, RenderMode.MIP}) {
            // the ramp is 10 + 2 i along x; the window [30, 50] is columns 10 to 20
            RenderResult img = renderRamp(m, ColourMap.GREY, new ColourWindow(30, 50));
            for (int i : new int[] {3, 10, 15, 20, 37}) {
                double[] p = DOWN_Z.project(new double[] {i, 20, 4}, SIZE, SIZE);
                int px = img.pixel((int) p[0], (int) p[1]);
                double value = 10 + 2 * i;
                int want = Pixels.channel((float) Math.max(0, Math.min(1, (value - 30) / 20)));
                assertEquals(want, Pixels.green(px), 1, m + " over column " + i);
            }
        }
    }
}
