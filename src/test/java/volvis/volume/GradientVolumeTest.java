package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;

import org.junit.jupiter.api.Test;

class GradientVolumeTest {
    private static Volume ramp(int nx, int ny, int nz, double[] spacing, double a, double b, double c) {
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    // linear in world coordinates
                    v[i + nx * (j + ny * k)] = (float) (a * i * spacing[0] + b * j * spacing[1] + c * k * spacing[2]);
                }
            }
        }
        return new Volume("ramp", DataType.FLOAT, new int[] {nx, ny, nz}, spacing, new double[] {0, 0, 0}, v);
    }

    @Test
    void gradientOfALinearRampIsItsSlopeEverywhereBordersIncluded() {
        Volume v = ramp(6, 5, 4, new double[] {1, 1, 1}, 2, -3, 0.5);
        GradientVolume g = GradientVolume.of(v);
        float[] d = new float[3];
        for (int k = 0; k < 4; k++) {
            for (int j = 0; j < 5; j++) {
                for (int i = 0; i < 6; i++) {
                    g.voxelGradient(i, j, k, d);
                    assertEquals(2, d[0], 1e-3, "x at " + i + "," + j + "," + k);
                    assertEquals(-3, d[1], 1e-3);
                    assertEquals(0.5, d[2], 1e-3);
                    assertEquals(Math.sqrt(4 + 9 + 0.25), g.voxelMagnitude(i, j, k), 1e-3);
                }
            }
        }
        assertEquals(Math.sqrt(4 + 9 + 0.25), g.maxMagnitude(), 1e-3);
        g.sampleTrilinearVoxel(2.5f, 1.25f, 3f, d);
        assertEquals(2, d[0], 1e-3);
        assertEquals(-3, d[1], 1e-3);
    }

    @Test
    void gradientIsDividedByTheSpacing() {
        // the same voxel values on a grid twice and four times as coarse: the slope halves and quarters
        Volume unit = ramp(5, 5, 5, new double[] {1, 1, 1}, 1, 1, 1);
        Volume coarse = new Volume("c", DataType.FLOAT, unit.dims(), new double[] {2, 4, 0.5}, new double[] {0, 0, 0}, unit.values());
        GradientVolume g = GradientVolume.of(coarse);
        float[] d = new float[3];
        for (int i = 0; i < 5; i++) {
            g.voxelGradient(i, 4 - i, 2, d);
            assertEquals(0.5, d[0], 1e-3);
            assertEquals(0.25, d[1], 1e-3);
            assertEquals(2, d[2], 1e-3);
        }
    }

    @Test
    void centralDifferencesOfAQuadraticAreExactInsideAndOneSidedAtBorders() {
        int n = 5;
        float[] v = new float[n];
        for (int i = 0; i < n; i++) {
            v[i] = i * i;
        }
        Volume vol = new Volume("q", DataType.FLOAT, new int[] {n, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        GradientVolume g = GradientVolume.of(vol);
        float[] d = new float[3];
        g.voxelGradient(0, 0, 0, d);
        assertEquals(1, d[0], 1e-3); // (1 - 0) / 1
        g.voxelGradient(2, 0, 0, d);
        assertEquals(4, d[0], 1e-3); // (9 - 1) / 2 = f'(2)
        g.voxelGradient(4, 0, 0, d);
        assertEquals(7, d[0], 1e-3); // (16 - 9) / 1
        assertEquals(0, d[1]);
        assertEquals(0, d[2]);
    }

    /** f = a x² + b y² + c z² on a grid of spacing s: its gradient (2a x, 2b y, 2c z) is linear, different per axis. */
    private static Volume quadratic(int n, double[] s, double a, double b, double c) {
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double x = i * s[0];
                    double y = j * s[1];
                    double z = k * s[2];
                    v[i + n * (j + n * k)] = (float) (a * x * x + b * y * y + c * z * z);
                }
            }
        }
        return new Volume("q", DataType.FLOAT, new int[] {n, n, n}, s, new double[] {0, 0, 0}, v);
    }

    @Test
    void theInterpolatedGradientOfAQuadraticIsItsExactLinearGradientInside() {
        // central differences of a quadratic are exact, and the trilinear interpolation of a linear
        // function is exact: so inside [1, n − 2] the renderer's gradient (Volume.locate, then
        // GradientVolume.interpolate, as the ray functions call them) is the analytic one. Each axis has
        // its own slope, so a weight applied to the wrong axis shows.
        double[] s = {1, 0.8, 1.25};
        Volume v = quadratic(12, s, 1.5, -0.7, 0.4);
        // both storages: floats (this small volume's) and shorts (a large volume's, or a heap without room)
        GradientVolume floats = GradientVolume.of(v);
        GradientVolume shorts = asShorts(v);
        assertEquals(GradientVolume.WIDE_BYTES_PER_VOXEL, floats.bytesPerVoxel());
        assertEquals(GradientVolume.BYTES_PER_VOXEL, shorts.bytesPerVoxel());
        exactInside(v, floats, s);
        exactInside(v, shorts, s);
    }

    /** The gradient of {@code v} as a heap with room for shorts only gets it (the floats ask for twice their 12 bytes a voxel). */
    private static GradientVolume asShorts(Volume v) {
        return GradientVolume.of(v, null, bytes -> bytes > GradientVolume.BYTES_PER_VOXEL * v.voxelCount() ? "no room" : null);
    }

    private static void exactInside(Volume v, GradientVolume g, double[] s) {
        double tol = 2e-4 * g.maxMagnitude();
        Random rnd = new Random(9);
        Cell cell = new Cell();
        float[] d = new float[3];
        float[] e = new float[3];
        for (int n = 0; n < 2000; n++) {
            float x = 1 + 9 * rnd.nextFloat();
            float y = 1 + 9 * rnd.nextFloat();
            float z = 1 + 9 * rnd.nextFloat();
            assertTrue(v.locate(x, y, z, cell));
            g.interpolate(cell, d);
            g.sampleTrilinearVoxel(x, y, z, e);
            String at = x + ", " + y + ", " + z;
            assertEquals(2 * 1.5 * x * s[0], d[0], tol, "x at " + at);
            assertEquals(2 * -0.7 * y * s[1], d[1], tol, "y at " + at);
            assertEquals(2 * 0.4 * z * s[2], d[2], tol, "z at " + at);
            for (int c = 0; c < 3; c++) {
                assertEquals(d[c], e[c], 0f, "the cell path and the point path agree");
            }
        }
    }

    @Test
    void aSteepFieldQuantisesWithoutWrapping() {
        // slopes of ±3e4, 1e6 and 5e9 value units per world unit, beyond the 16-bit range of 32767
        for (double slope : new double[] {3e4, 1e6, 5e9}) {
            Volume v = ramp(6, 5, 4, new double[] {1, 0.5, 2}, slope, -slope / 3, slope / 7);
            GradientVolume g = GradientVolume.of(v);
            float[] d = new float[3];
            for (int k = 0; k < 4; k++) {
                for (int j = 0; j < 5; j++) {
                    for (int i = 0; i < 6; i++) {
                        g.voxelGradient(i, j, k, d);
                        assertEquals(slope, d[0], 1e-4 * slope, "x at " + i + "," + j + "," + k + " for slope " + slope);
                        assertEquals(-slope / 3, d[1], 1e-4 * slope);
                        assertEquals(slope / 7, d[2], 1e-4 * slope);
                    }
                }
            }
            double m = slope * Math.sqrt(1 + 1 / 9.0 + 1 / 49.0);
            assertEquals(m, g.maxMagnitude(), 1e-4 * m);
        }
        // neighbours at ±Float.MAX_VALUE over a spacing of 1e-3: the differences overflow floats; they are
        // clamped, finite, and of the right sign
        float[] vals = new float[27];
        vals[13] = Float.MAX_VALUE;
        vals[12] = -Float.MAX_VALUE;
        Volume v = new Volume("extreme", DataType.FLOAT, new int[] {3, 3, 3}, new double[] {1e-3, 1, 1}, new double[] {0, 0, 0}, vals);
        GradientVolume g = GradientVolume.of(v);
        assertTrue(Float.isFinite(g.maxMagnitude()) && g.maxMagnitude() > 1e38, "max " + g.maxMagnitude());
        float[] d = new float[3];
        g.voxelGradient(0, 1, 1, d);
        assertTrue(d[0] > 1e38 && Float.isFinite(d[0]), "rising from −max to +max: " + d[0]);
        g.voxelGradient(1, 1, 1, d);
        assertTrue(d[0] > 1e38 && Float.isFinite(d[0]), "rising from −max to 0: " + d[0]);
        g.voxelGradient(2, 1, 1, d);
        assertTrue(d[0] < -1e38 && Float.isFinite(d[0]), "falling from +max to 0: " + d[0]);
        for (float b : g.blockMaxMagnitude()) {
            assertTrue(Float.isFinite(b));
        }
        for (int b = 0; b < v.blockBounds().blockCount(); b++) {
            assertTrue(Float.isFinite(v.blockBounds().lower()[b]) && Float.isFinite(v.blockBounds().upper()[b]));
        }
    }

    @Test
    void quantisationSaturatesInsteadOfWrapping() {
        assertEquals(Short.MAX_VALUE, GradientVolume.quantise(32767.6));
        assertEquals(Short.MAX_VALUE, GradientVolume.quantise(1e30));
        assertEquals(-Short.MAX_VALUE, GradientVolume.quantise(-40000));
        assertEquals(-12, GradientVolume.quantise(-12.4));
    }

    @Test
    void aCancelledLoadStopsTheGradientToo() throws Exception {
        Volume v = Phantoms.sheppLoganHead(64);
        Throwable[] thrown = {null};
        Thread t = new Thread(() -> {
            // the loader's thread is interrupted by Cancel: the computation stops instead of running on
            Thread.currentThread().interrupt();
            try {
                GradientVolume.of(v);
            } catch (Throwable e) {
                thrown[0] = e;
            }
        });
        t.start();
        t.join();
        org.junit.jupiter.api.Assertions.assertTrue(thrown[0] instanceof java.util.concurrent.CancellationException, String.valueOf(thrown[0]));
        // and a thread that is not interrupted computes it
        org.junit.jupiter.api.Assertions.assertTrue(GradientVolume.of(v).maxMagnitude() > 0);
    }

    @Test
    void eachPassStopsAtItsFirstSliceOnceTheCallerIsInterrupted() throws Exception {
        Volume v = Phantoms.sheppLoganHead(32);
        // interrupted before the call: no slice of the first pass is done
        double[] first = cancelledRun(v, false);
        assertEquals(0, first[1], "slices reported");
        // interrupted as the first pass ends: the second does no slice either (progress stays at 1/2)
        double[] second = cancelledRun(v, true);
        assertEquals(0.5, second[0], 0, "progress when stopped");
        assertEquals(32, second[1], "slices reported");
    }

    /** {largest progress reported, slices reported} of a gradient whose caller is interrupted before it, or as the first pass ends. */
    private static double[] cancelledRun(Volume v, boolean atHalf) throws Exception {
        double[] seen = {0, 0};
        Throwable[] thrown = {null};
        Thread t = new Thread(() -> {
            Thread caller = Thread.currentThread();
            if (!atHalf) {
                caller.interrupt();
            }
            try {
                GradientVolume.of(v, f -> {
                    synchronized (seen) {
                        seen[0] = Math.max(seen[0], f);
                        seen[1]++;
                        if (atHalf && seen[1] == v.nz()) {
                            caller.interrupt();
                        }
                    }
                });
            } catch (Throwable e) {
                thrown[0] = e;
            }
        });
        t.start();
        t.join();
        org.junit.jupiter.api.Assertions.assertTrue(thrown[0] instanceof java.util.concurrent.CancellationException, String.valueOf(thrown[0]));
        return seen;
    }

    /** The definition voxel by voxel, in double: (f(hi) − f(lo)) / ((hi − lo) s) with lo, hi the neighbours within the grid. */
    private static void centralDifference(Volume v, int i, int j, int k, double[] dest) {
        double[] s = v.spacing();
        int[] n = v.dims();
        int[] c = {i, j, k};
        for (int axis = 0; axis < 3; axis++) {
            if (n[axis] < 2) {
                dest[axis] = 0;
                continue;
            }
            int[] lo = c.clone();
            int[] hi = c.clone();
            lo[axis] = Math.max(0, c[axis] - 1);
            hi[axis] = Math.min(n[axis] - 1, c[axis] + 1);
            dest[axis] = ((double) v.voxel(hi[0], hi[1], hi[2]) - v.voxel(lo[0], lo[1], lo[2])) / ((hi[axis] - lo[axis]) * s[axis]);
        }
    }

    @Test
    void theRowKernelGivesTheBitsOfThePerVoxelDifferenceOnEveryShape() {
        Random rnd = new Random(7);
        int[][] shapes = {{6, 5, 4}, {7, 1, 5}, {2, 3, 2}, {1, 1, 1}, {1, 4, 3}, {5, 4, 1}};
        for (int[] d : shapes) {
            float[] f = new float[d[0] * d[1] * d[2]];
            for (int i = 0; i < f.length; i++) {
                f[i] = (float) (rnd.nextGaussian() * 1000);
            }
            Volume v = new Volume("r", DataType.FLOAT, d, new double[] {0.7, 1.3, 2.1}, new double[] {0, 0, 0}, f);
            GradientVolume.Rows rows = new GradientVolume.Rows(v);
            double[] g = new double[3];
            for (int k = 0; k < d[2]; k++) {
                for (int j = 0; j < d[1]; j++) {
                    rows.compute(j, k);
                    for (int i = 0; i < d[0]; i++) {
                        centralDifference(v, i, j, k, g);
                        String at = java.util.Arrays.toString(d) + " at " + i + "," + j + "," + k;
                        assertEquals(g[0], rows.gx[i], 0, "x " + at);
                        assertEquals(g[1], rows.gy[i], 0, "y " + at);
                        assertEquals(g[2], rows.gz[i], 0, "z " + at);
                    }
                }
            }
        }
    }

    @Test
    void progressCountsEverySliceOfBothPassesAndEndsAtOne() {
        Volume v = ramp(6, 5, 7, new double[] {1, 1, 1}, 1, 2, 3);
        java.util.List<Double> seen = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
        GradientVolume g = GradientVolume.of(v, seen::add);
        assertEquals(2 * 7, seen.size(), "one call per slice per pass");
        assertEquals(1.0, seen.stream().mapToDouble(Double::doubleValue).max().orElse(0), 1e-12);
        assertEquals(14, seen.stream().distinct().count(), "each call a new fraction");
        assertTrue(seen.stream().allMatch(f -> f > 0 && f <= 1));
        // and the same gradient as without a listener
        float[] a = new float[3];
        float[] b = new float[3];
        GradientVolume plain = GradientVolume.of(v);
        for (int k = 0; k < 7; k++) {
            g.voxelGradient(2, 3, k, a);
            plain.voxelGradient(2, 3, k, b);
            assertEquals(b[0], a[0], 0);
            assertEquals(b[2], a[2], 0);
        }
    }

    /**
     * Each block's bound (cells of BlockBounds.SIZE voxels a side, one voxel more on the far side) is at least
     * the largest magnitude of its voxels, which interpolation at a voxel gives back, and within a little of it.
     */
    @Test
    void aBlocksMagnitudeBoundHoldsItsLargestVoxelAndEverySampleInIt() {
        Random rnd = new Random(5);
        int[] n = {11, 9, 7};
        float[] vals = new float[n[0] * n[1] * n[2]];
        for (int i = 0; i < vals.length; i++) {
            vals[i] = 100 * rnd.nextFloat();
        }
        GradientVolume g = GradientVolume.of(new Volume("noise", DataType.FLOAT, n, new double[] {1, 0.5, 2}, new double[] {0, 0, 0}, vals));
        float[] bound = g.blockMaxMagnitude();
        int bx = BlockBounds.blocks(n[0]);
        int by = BlockBounds.blocks(n[1]);
        int bz = BlockBounds.blocks(n[2]);
        assertEquals(bx * by * bz, bound.length);
        float[] d = new float[3];
        for (int kb = 0; kb < bz; kb++) {
            for (int jb = 0; jb < by; jb++) {
                for (int ib = 0; ib < bx; ib++) {
                    int[] lo = {ib * BlockBounds.SIZE, jb * BlockBounds.SIZE, kb * BlockBounds.SIZE};
                    int[] hi = new int[3];
                    for (int a = 0; a < 3; a++) {
                        hi[a] = Math.min(n[a] - 1, lo[a] + BlockBounds.SIZE);
                    }
                    float largest = 0;
                    for (int k = lo[2]; k <= hi[2]; k++) {
                        for (int j = lo[1]; j <= hi[1]; j++) {
                            for (int i = lo[0]; i <= hi[0]; i++) {
                                largest = Math.max(largest, g.voxelMagnitude(i, j, k));
                            }
                        }
                    }
                    float b = bound[ib + bx * (jb + by * kb)];
                    String at = "block " + ib + "," + jb + "," + kb;
                    assertTrue(largest > 0 && largest <= b && b <= largest * 1.001f, at + ": " + b + " for a largest voxel of " + largest);
                    for (int s = 0; s < 200; s++) {
                        g.sampleTrilinearVoxel(lo[0] + (hi[0] - lo[0]) * rnd.nextFloat(), lo[1] + (hi[1] - lo[1]) * rnd.nextFloat(),
                                lo[2] + (hi[2] - lo[2]) * rnd.nextFloat(), d);
                        assertTrue((float) Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= b, at);
                    }
                }
            }
        }
        // a constant field: no gradient anywhere, and bounds that hold its magnitudes of 0
        GradientVolume flat = GradientVolume.of(new Volume("flat", DataType.FLOAT, n, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[vals.length]));
        for (float b : flat.blockMaxMagnitude()) {
            assertTrue(b >= 0, "bound " + b);
        }
    }

    /**
     * Each cell's level (its low corner's index; its block the block of that corner) gives a bound at least the
     * largest of its eight corners' magnitudes, widened for rounding as a block's is, and the lowest level that
     * does; every sample in the cell stays under it. Values of mixed scale, so that cells of one block differ.
     */
    @Test
    void aCellsLevelIsTheLowestThatHoldsItsCornersAndBoundsEverySampleInIt() {
        Random rnd = new Random(9);
        // and many cells (40^3), so that some lie within the rounding allowance of a level's bound
        // and values near the float's least normal (1e-36), where the widening's absolute term counts
        for (int[] n : new int[][] {{11, 9, 7}, {1, 6, 9}, {8, 1, 5}, {6, 7, 1}, {40, 40, 40}, {7, 6, 5, -36}}) {
            float scale = n.length > 3 ? (float) Math.pow(10, n[3]) : 100;
            n = java.util.Arrays.copyOf(n, 3);
            float[] vals = new float[n[0] * n[1] * n[2]];
            for (int i = 0; i < vals.length; i++) {
                vals[i] = scale * rnd.nextFloat() * (i % 7 == 0 ? 1 : 0.01f);
            }
            GradientVolume g = GradientVolume.of(new Volume("mixed", DataType.FLOAT, n, new double[] {1, 0.5, 2}, new double[] {0, 0, 0}, vals));
            byte[] levels = g.cellLevels();
            float[] blocks = g.blockMaxMagnitude();
            assertEquals(vals.length, levels.length);
            int bx = BlockBounds.blocks(n[0]);
            int by = BlockBounds.blocks(n[1]);
            int below = 0;
            int cells = 0;
            float[] d = new float[3];
            for (int k = 0; k < Math.max(1, n[2] - 1); k++) {
                for (int j = 0; j < Math.max(1, n[1] - 1); j++) {
                    for (int i = 0; i < Math.max(1, n[0] - 1); i++) {
                        float largest = 0;
                        for (int c = 0; c < 8; c++) {
                            largest = Math.max(largest, g.voxelMagnitude(Math.min(i + (c & 1), n[0] - 1),
                                    Math.min(j + (c >> 1 & 1), n[1] - 1), Math.min(k + (c >> 2), n[2] - 1)));
                        }
                        float widened = largest * (1 + 1e-5f) + Float.MIN_NORMAL;
                        float block = blocks[(i >> BlockBounds.SHIFT) + bx * ((j >> BlockBounds.SHIFT) + by * (k >> BlockBounds.SHIFT))];
                        byte q = levels[i + n[0] * (j + n[1] * k)];
                        float bound = GradientVolume.cellBound(block, q);
                        String at = java.util.Arrays.toString(n) + " cell " + i + "," + j + "," + k + " level " + (q & 0xFF);
                        assertTrue(bound >= widened, at + ": " + bound + " under " + widened);
                        assertTrue((q & 0xFF) == 0 || GradientVolume.cellBound(block, (byte) (q - 1)) < widened, at + ": not the lowest");
                        for (int s = 0; s < (cells < 1000 ? 40 : 2); s++) {
                            float x = Math.min(i + rnd.nextFloat(), n[0] - 1);
                            float y = Math.min(j + rnd.nextFloat(), n[1] - 1);
                            float z = Math.min(k + rnd.nextFloat(), n[2] - 1);
                            g.sampleTrilinearVoxel(x, y, z, d);
                            assertTrue((float) Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= bound, at);
                        }
                        cells++;
                        below += bound < 0.5f * block ? 1 : 0;
                    }
                }
            }
            assertTrue(below > cells / 8, "the cells' bounds are tighter than their blocks': " + below + " of " + cells + " under half");
        }
    }

    @Test
    void theLevelOfABoundIsTheLowestThatReachesIt() {
        Random rnd = new Random(13);
        for (int t = 0; t < 20000; t++) {
            float block = (float) Math.pow(10, 8 * rnd.nextDouble() - 4);
            float w = block * (float) Math.pow(2, -18 * rnd.nextDouble());
            int q = GradientVolume.level(w, block);
            assertTrue(q >= 0 && q <= 255);
            assertTrue(GradientVolume.cellBound(block, (byte) q) >= w, w + " in " + block + ": level " + q);
            assertTrue(q == 0 || GradientVolume.cellBound(block, (byte) (q - 1)) < w, w + " in " + block + ": level " + q + " not the lowest");
        }
        assertEquals(255, GradientVolume.level(3.5f, 3.5f), "the block's own bound");
        assertEquals(0, GradientVolume.level(Float.MIN_NORMAL, 1f), "far below the lowest level");
        assertEquals(0, GradientVolume.level(0f, 1f));
        // 16 levels an octave, 1/16 of the octave's base apart: 1/2 is 16 under the block's bound, 31/32 one
        assertEquals(255 - 16, GradientVolume.level(0.5f, 1f));
        assertEquals(255 - 15, GradientVolume.level(Math.nextUp(0.5f), 1f));
        assertEquals(255 - 15, GradientVolume.level(0.5f * (1 + 1 / 16f), 1f));
        assertEquals(254, GradientVolume.level(31 / 32f, 1f));
        assertEquals(255, GradientVolume.level(Math.nextUp(31 / 32f), 1f));
        // the lowest level, 2^-16 (1 + 1/16) of the block's bound, and the next, 2^-16 (1 + 2/16)
        float lowest = (float) Math.pow(2, -16) * 17 / 16;
        assertEquals(0, GradientVolume.level(4 * lowest, 4f));
        assertEquals(1, GradientVolume.level(Math.nextUp(4 * lowest), 4f));
        assertEquals(1, GradientVolume.level(4 * (float) Math.pow(2, -16) * 18 / 16, 4f));
        assertEquals(2, GradientVolume.level(Math.nextUp(4 * (float) Math.pow(2, -16) * 18 / 16), 4f));
    }

    /**
     * The ratio of a cell's bound to its block's is a rounded float: just above a level it can round onto the
     * level, exactly on one past it. Cases of both, found by search, still get the lowest level that holds.
     */
    @Test
    void aRatioRoundedAcrossALevelStillGivesTheLowestLevelThatHolds() {
        Random rnd = new Random(21);
        int up = 0;
        int down = 0;
        for (int t = 0; t < 1_000_000 && (up < 5 || down < 5); t++) {
            float block = 1 + 1000 * rnd.nextFloat();
            int k = 1 + rnd.nextInt(253);
            float atLevel = GradientVolume.cellBound(block, (byte) k);
            float fraction = GradientVolume.cellBound(1f, (byte) k);
            float above = Math.nextUp(atLevel);
            if (above / block <= fraction) {
                up++;
                assertEquals(k + 1, GradientVolume.level(above, block), above + " in " + block + ", just above level " + k);
            }
            if (atLevel / block > fraction) {
                down++;
                assertEquals(k, GradientVolume.level(atLevel, block), atLevel + " in " + block + ", on level " + k);
            }
        }
        assertTrue(up >= 5 && down >= 5, "cases found: " + up + " rounded down onto a level, " + down + " rounded up past one");
    }

    /**
     * A gradient held as floats (small volumes) and the same gradient held as shorts (what a heap without room
     * for floats, or a large volume, gets) give the same numbers bit for bit: interpolated through a located
     * cell as the renderer asks, at voxels, their magnitudes, and the bounds built on them. Noise over a
     * large range, anisotropic spacing, and a volume one voxel thick (a stride of 0).
     */
    @Test
    void aGradientHeldAsFloatsGivesTheSameBitsAsOneHeldAsShorts() {
        Random rnd = new Random(31);
        for (int[] n : new int[][] {{13, 10, 9}, {7, 1, 6}}) {
            int count = n[0] * n[1] * n[2];
            float[] vals = new float[count];
            for (int i = 0; i < count; i++) {
                vals[i] = (float) (Math.pow(10, 4 * rnd.nextDouble()) * (rnd.nextBoolean() ? 1 : -1));
            }
            Volume v = new Volume("noise", DataType.FLOAT, n, new double[] {0.7, 1, 2.5}, new double[] {0, 0, 0}, vals);
            GradientVolume floats = GradientVolume.of(v, null, bytes -> null);
            GradientVolume shorts = asShorts(v);
            assertEquals(GradientVolume.WIDE_BYTES_PER_VOXEL, floats.bytesPerVoxel());
            assertEquals(GradientVolume.BYTES_PER_VOXEL, shorts.bytesPerVoxel());
            assertEquals(Float.floatToIntBits(shorts.maxMagnitude()), Float.floatToIntBits(floats.maxMagnitude()));
            assertTrue(java.util.Arrays.equals(shorts.blockMaxMagnitude(), floats.blockMaxMagnitude()), "block bounds");
            assertTrue(java.util.Arrays.equals(shorts.cellLevels(), floats.cellLevels()), "cell levels");
            float[] a = new float[3];
            float[] b = new float[3];
            for (int k = 0; k < n[2]; k++) {
                for (int j = 0; j < n[1]; j++) {
                    for (int i = 0; i < n[0]; i++) {
                        floats.voxelGradient(i, j, k, a);
                        shorts.voxelGradient(i, j, k, b);
                        assertTrue(java.util.Arrays.equals(a, b), "voxel " + i + "," + j + "," + k);
                        assertEquals(Float.floatToIntBits(shorts.voxelMagnitude(i, j, k)), Float.floatToIntBits(floats.voxelMagnitude(i, j, k)));
                    }
                }
            }
            Cell c = new Cell();
            int differentCells = 0;
            for (int t = 0; t < 5000; t++) {
                float x = (n[0] - 1) * rnd.nextFloat();
                float y = (n[1] - 1) * rnd.nextFloat();
                float z = (n[2] - 1) * rnd.nextFloat();
                assertTrue(v.locate(x, y, z, c));
                floats.interpolate(c, a);
                shorts.interpolate(c, b);
                assertTrue(java.util.Arrays.equals(a, b), "at " + x + "," + y + "," + z + ": " + java.util.Arrays.toString(a) + " against "
                        + java.util.Arrays.toString(b));
                differentCells += a[0] != 0 || a[1] != 0 || a[2] != 0 ? 1 : 0;
            }
            assertTrue(differentCells > 4000, "the samples see a gradient: " + differentCells);
        }
    }

    /** Floats only up to WIDE_MAX_BYTES and while the heap has, and the budget grants, twice their size; else shorts. Nothing is allocated. */
    @Test
    void theGradientIsHeldAsFloatsOnlyWhenSmallAndTheHeapHasTwiceTheirRoom() {
        long limit = GradientVolume.WIDE_MAX_BYTES / GradientVolume.WIDE_BYTES_PER_VOXEL;
        long plenty = Long.MAX_VALUE;
        assertTrue(GradientVolume.wide(limit, plenty, bytes -> null));
        assertTrue(!GradientVolume.wide(limit + 1, plenty, bytes -> null), "above the size limit, whatever the heap");
        assertEquals(GradientVolume.WIDE_BYTES_PER_VOXEL, GradientVolume.bytesPerVoxel(limit));
        assertEquals(GradientVolume.BYTES_PER_VOXEL, GradientVolume.bytesPerVoxel(limit + 1));
        long n = 1000;
        long room = 2 * GradientVolume.WIDE_BYTES_PER_VOXEL * n;
        long[] asked = new long[1];
        assertTrue(!GradientVolume.wide(n, plenty, bytes -> {
            asked[0] = bytes;
            return "no room";
        }), "a budget that refuses");
        assertEquals(room, asked[0], "twice the floats' room asked for");
        assertTrue(GradientVolume.wide(n, plenty, bytes -> bytes <= room ? null : "no room"));
        // the heap's free room, read before the budget is asked (which would collect it)
        assertTrue(GradientVolume.wide(n, room, bytes -> null));
        asked[0] = 0;
        assertTrue(!GradientVolume.wide(n, room - 1, bytes -> {
            asked[0] = bytes;
            return null;
        }), "too little free in the heap as it is");
        assertEquals(0, asked[0], "the budget is not asked once the heap's free room is too small");
    }
}
