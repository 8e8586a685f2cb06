package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.junit.jupiter.api.Test;

class VolumeTest {
    /** f = a + bx + cy + dz + exy + fyz + gxz + hxyz, in voxel coordinates. */
    private static double multilinear(double[] c, double x, double y, double z) {
        return c[0] + c[1] * x + c[2] * y + c[3] * z + c[4] * x * y + c[5] * y * z + c[6] * x * z + c[7] * x * y * z;
    }

    private static Volume sampled(int nx, int ny, int nz, double[] c) {
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    v[i + nx * (j + ny * k)] = (float) multilinear(c, i, j, k);
                }
            }
        }
        return new Volume("f", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void trilinearReproducesEveryMultilinearFunction() {
        Random rnd = new Random(7);
        for (int trial = 0; trial < 20; trial++) {
            double[] c = new double[8];
            for (int t = 0; t < 8; t++) {
                c[t] = rnd.nextDouble() * 4 - 2;
            }
            Volume vol = sampled(5, 6, 7, c);
            for (int s = 0; s < 500; s++) {
                double x = rnd.nextDouble() * 4;
                double y = rnd.nextDouble() * 5;
                double z = rnd.nextDouble() * 6;
                double want = multilinear(c, x, y, z);
                assertEquals(want, vol.sampleTrilinearVoxel((float) x, (float) y, (float) z), 2e-4 * (1 + Math.abs(want)),
                        "at " + x + ", " + y + ", " + z);
            }
        }
    }

    @Test
    void aLineOrAPointOfVoxelsSaysItHasNothingToDrawAndASheetDoesNot() {
        assertEquals(null, sampled(2, 2, 2, new double[8]).nothingToDraw());
        for (int[] sheet : new int[][] {{1, 3, 4}, {3, 1, 4}, {3, 4, 1}}) {
            assertEquals(null, sampled(sheet[0], sheet[1], sheet[2], new double[8]).nothingToDraw(), java.util.Arrays.toString(sheet));
        }
        for (int[] line : new int[][] {{5, 1, 1}, {1, 5, 1}, {1, 1, 5}}) {
            String why = sampled(line[0], line[1], line[2], new double[8]).nothingToDraw();
            assertEquals(line[0] + " x " + line[1] + " x " + line[2] + " voxels is a line, which has no area to draw: the image is empty"
                    + " (a volume needs two or more voxels along at least two axes)", why);
        }
        assertEquals("1 x 1 x 1 voxels is a single point, which has no area to draw: the image is empty"
                + " (a volume needs two or more voxels along at least two axes)", sampled(1, 1, 1, new double[8]).nothingToDraw());
    }

    @Test
    void samplesAtVoxelPositionsAreTheVoxelValues() {
        Volume vol = sampled(4, 3, 5, new double[] {1, 2, -3, 0.5, 1, -1, 0.25, 0.1});
        for (int k = 0; k < 5; k++) {
            for (int j = 0; j < 3; j++) {
                for (int i = 0; i < 4; i++) {
                    assertEquals(vol.voxel(i, j, k), vol.sampleTrilinearVoxel(i, j, k), 1e-5);
                    assertEquals(vol.voxel(i, j, k), vol.sampleNearestVoxel(i, j, k));
                }
            }
        }
    }

    @Test
    void farFacesInterpolateWithinTheLastCellAndBeyondIsEmpty() {
        Volume vol = sampled(3, 3, 3, new double[] {5, 1, 10, 100, 0, 0, 0, 0});
        // exactly on the far faces and the far corner: no index out of range, exact values
        assertEquals(5 + 2 + 10 * 1.5 + 100 * 2, vol.sampleTrilinearVoxel(2f, 1.5f, 2f), 1e-4);
        assertEquals(5 + 2 + 20 + 200, vol.sampleTrilinearVoxel(2f, 2f, 2f), 1e-4);
        assertEquals(5 + 2 + 20 + 200, vol.sampleNearestVoxel(2f, 2f, 2f));
        // beyond any face the sample is empty
        assertEquals(0f, vol.sampleTrilinearVoxel(2.0001f, 1f, 1f));
        assertEquals(0f, vol.sampleTrilinearVoxel(-0.0001f, 1f, 1f));
        assertEquals(0f, vol.sampleNearestVoxel(1f, 2.01f, 1f));
        assertEquals(0f, vol.sampleNearestVoxel(1f, 1f, -0.2f));
        assertEquals(0f, vol.sampleTrilinearVoxel(Float.NaN, 1f, 1f));
    }

    @Test
    void nearestPicksTheClosestVoxel() {
        Volume vol = sampled(4, 4, 4, new double[] {0, 1, 10, 100, 0, 0, 0, 0});
        assertEquals(1 + 20 + 300, vol.sampleNearestVoxel(1.49f, 2.2f, 2.51f));
        assertEquals(2 + 10 + 0, vol.sampleNearestVoxel(1.5f, 0.5f, 0.49f));
    }

    @Test
    void worldSamplingUsesSpacingAndOrigin() {
        float[] v = new float[2 * 2 * 2];
        for (int k = 0; k < 2; k++) {
            for (int j = 0; j < 2; j++) {
                for (int i = 0; i < 2; i++) {
                    v[i + 2 * (j + 2 * k)] = i + 10 * j + 100 * k;
                }
            }
        }
        Volume vol = new Volume("w", DataType.FLOAT, new int[] {2, 2, 2}, new double[] {2, 4, 0.5}, new double[] {10, -5, 1}, v);
        assertEquals(0.5 + 10 * 0.25 + 100 * 0.5, vol.sampleTrilinear(11, -4, 1.25), 1e-5);
        assertEquals(1 + 10 + 100, vol.sampleNearest(12, -1, 1.5));
        assertEquals(0f, vol.sampleTrilinear(9.9, -4, 1.25));
        assertEquals(new double[] {11, -3, 1.25}[0], vol.centre()[0]);
    }

    @Test
    void histogramCoversNegativeAndFractionalValues() {
        float[] v = {-2.5f, -1f, 0f, 0.25f, 1.5f, 1.5f};
        Histogram h = Histogram.of(v, -2.5, 1.5, 4);
        assertEquals(6, h.total());
        assertEquals(1, h.count(0)); // [-2.5, -1.5)
        assertEquals(1, h.count(1)); // [-1.5, -0.5): -1
        assertEquals(2, h.count(2)); // [-0.5, 0.5): 0, 0.25
        assertEquals(2, h.count(3)); // the maximum falls in the last bin
        Volume vol = new Volume("n", DataType.SHORT, new int[] {6, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[] {-300, -300, -1, 0, 7, 12});
        assertEquals(-300, vol.min());
        assertEquals(12, vol.max());
        assertEquals(313, vol.histogram().bins());
        assertEquals(2, vol.histogram().count(0));
        assertEquals(1, vol.histogram().count(312));
    }

    @Test
    void rejectsInconsistentShapes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Volume("x", DataType.BYTE,
                new int[] {2, 2, 2}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new float[7]));
        assertEquals("expected 8 values, got 7", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Volume("x", DataType.BYTE,
                new int[] {2, 2, 2}, new double[] {1, 0, 1}, new double[] {0, 0, 0}, new float[8]));
    }

    @Test
    void theMarschnerLobbGradientIsTheDerivativeOfItsSignal() {
        java.util.Random r = new java.util.Random(11);
        double h = 1e-6;
        double[] g = new double[3];
        for (int n = 0; n < 200; n++) {
            double x = 2 * r.nextDouble() - 1;
            double y = 2 * r.nextDouble() - 1;
            double z = 2 * r.nextDouble() - 1;
            Phantoms.marschnerLobbGradient(x, y, z, g);
            double[] p = {x, y, z};
            for (int a = 0; a < 3; a++) {
                double[] lo = p.clone();
                double[] hi = p.clone();
                lo[a] -= h;
                hi[a] += h;
                double d = (Phantoms.marschnerLobb(hi[0], hi[1], hi[2]) - Phantoms.marschnerLobb(lo[0], lo[1], lo[2])) / (2 * h);
                assertEquals(d, g[a], 1e-5 * Math.max(1, Math.abs(d)), "axis " + a + " at " + x + ", " + y + ", " + z);
            }
        }
        // on the axis r = 0 the radial part is 0
        Phantoms.marschnerLobbGradient(0, 0, 0.5, g);
        assertEquals(0, g[0], 0);
        assertEquals(0, g[1], 0);
    }

    @Test
    void aPhantomOneVoxelWideHoldsItsCentre() {
        // a single voxel sits at the centre of [-1, 1]^3, as the middle voxel of three does
        assertEquals(Phantoms.marschnerLobb(3).voxel(1, 1, 1), Phantoms.marschnerLobb(1).voxel(0, 0, 0), 0);
        assertEquals((float) Phantoms.marschnerLobb(0, 0, 0), Phantoms.marschnerLobb(1).voxel(0, 0, 0), 1e-6);
    }
}
