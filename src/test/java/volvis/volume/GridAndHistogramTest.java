package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.TestMatrices;

/**
 * The data model's small parts on cases worked out by hand: shear detection, grid identity and its
 * message form, the series' same-grid test, histograms summed over steps, the joint histogram of a
 * field whose gradients are known, gradients sampled at and beyond the box, and the sample types.
 */
class GridAndHistogramTest {
    /** Row-major 3 x 3 with columns a, b, c. */
    private static double[] columns(double[] a, double[] b, double[] c) {
        return new double[] {a[0], b[0], c[0], a[1], b[1], c[1], a[2], b[2], c[2]};
    }

    @Test
    void orthogonalColumnsOfAnyLengthAreNotShearedAnyNonOrthogonalPairIs() {
        double s = Math.sqrt(0.5);
        assertFalse(Grid.isSheared(columns(new double[] {2, 0, 0}, new double[] {0, 3, 0}, new double[] {0, 0, 4})));
        assertFalse(Grid.isSheared(columns(new double[] {2 * s, 2 * s, 0}, new double[] {-3 * s, 3 * s, 0}, new double[] {0, 0, 0.5})),
                "rotated and scaled");
        assertTrue(Grid.isSheared(columns(new double[] {1, 0, 0}, new double[] {0.5, 1, 0}, new double[] {0, 0, 1})), "axes 1 and 2");
        assertTrue(Grid.isSheared(columns(new double[] {1, 0, 0}, new double[] {0, 1, 0}, new double[] {0.5, 0, 1})), "axes 1 and 3");
        assertTrue(Grid.isSheared(columns(new double[] {1, 0, 0}, new double[] {0, 1, 0}, new double[] {0, 0.5, 1})), "axes 2 and 3");
        // relative to the columns' lengths: a cosine of 1e-5 between a 1000-long axis and a unit one is not shear
        assertFalse(Grid.isSheared(columns(new double[] {1000, 0, 0}, new double[] {1e-5, 1, 0}, new double[] {0, 0, 1})));
        assertTrue(Grid.isSheared(columns(new double[] {1, 0, 0}, new double[] {0, 1, 0}, new double[] {0, 1e-3, 1})));
        assertFalse(Grid.isSheared(columns(new double[] {1000, 0, 0}, new double[] {1e-2, 1000, 0}, new double[] {0, 0, 1000})),
                "a cosine of 1e-8 between two long axes");
    }

    @Test
    void gridsAreEqualByValueAndDescribeThemselves() {
        Grid g = Grid.of(new int[] {64, 64, 93}, new double[] {3.2, 3.2, 1.5}, new double[] {0, 0, 0});
        Grid same = Grid.of(new int[] {64, 64, 93}, new double[] {3.2, 3.2, 1.5}, new double[] {0, 0, 0});
        assertEquals(g, same);
        assertEquals(g.hashCode(), same.hashCode());
        assertNotEquals(g, Grid.of(new int[] {64, 64, 92}, new double[] {3.2, 3.2, 1.5}, new double[] {0, 0, 0}));
        assertNotEquals(g, Grid.of(new int[] {64, 64, 93}, new double[] {3.2, 3.2, 1.6}, new double[] {0, 0, 0}));
        assertNotEquals(g, Grid.of(new int[] {64, 64, 93}, new double[] {3.2, 3.2, 1.5}, new double[] {0, 0, 1}));
        assertNotEquals(g, new Grid(new int[] {64, 64, 93}, new double[] {3.2, 3.2, 1.5}, new double[] {0, 0, 0},
                new double[] {0, 1, 0, -1, 0, 0, 0, 0, 1}));
        assertNotEquals(g, "64 x 64 x 93");
        assertEquals("64 x 64 x 93, spacing 3.20000 3.20000 1.50000, origin 0 0 0", g.describe(), "six significant digits");
        assertEquals(g.describe(), g.toString());
        Grid turned = new Grid(new int[] {2, 3, 4}, new double[] {1, 1, 1}, new double[] {-7, 1e15, 0.125},
                new double[] {0, 1, 0, -1, 0, 0, 0, 0, 1});
        assertEquals("2 x 3 x 4, spacing 1 1 1, origin -7 1.00000e+15 0.125000, direction 0 1 0 -1 0 0 0 0 1", turned.describe());
    }

    @Test
    void aBadGridNamesTheAxis() {
        IllegalArgumentException d = assertThrows(IllegalArgumentException.class,
                () -> Grid.of(new int[] {4, 0, 4}, new double[] {1, 1, 1}, new double[] {0, 0, 0}));
        assertTrue(d.getMessage().startsWith("dimension 2 "), d.getMessage());
        IllegalArgumentException s = assertThrows(IllegalArgumentException.class,
                () -> Grid.of(new int[] {4, 4, 4}, new double[] {1, 1, -1}, new double[] {0, 0, 0}));
        assertTrue(s.getMessage().startsWith("spacing 3 "), s.getMessage());
        IllegalArgumentException o = assertThrows(IllegalArgumentException.class,
                () -> Grid.of(new int[] {4, 4, 4}, new double[] {1, 1, 1}, new double[] {Double.NaN, 0, 0}));
        assertTrue(o.getMessage().startsWith("origin 1 "), o.getMessage());
        IllegalArgumentException a = assertThrows(IllegalArgumentException.class,
                () -> Grid.fromAffine(new int[] {4, 4, 4}, new double[] {1, 0, 0, 0, 0, 0, 0, 0, 1}, new double[] {0, 0, 0}));
        assertTrue(a.getMessage().startsWith("axis 2 "), a.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Grid(new int[] {4, 4, 4}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, new double[] {1, 0, 0, 0, 1, 0, 0, 0, 0.5}), "a direction column of length 0.5");
        // columns a hair off orthonormal are accepted
        new Grid(new int[] {4, 4, 4}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new double[] {1, 1e-6, 0, -1e-6, 1, 0, 0, 0, 1});
    }

    @Test
    void gridsOfASeriesAreTheSameWithinAMillionthOfAVoxel() {
        Grid g = Grid.of(new int[] {10, 10, 10}, new double[] {2, 2, 4}, new double[] {5, 6, 7});
        double tol = 1e-6 * 4;
        assertTrue(g.sameAs(Grid.of(new int[] {10, 10, 10}, new double[] {2 + 0.5 * tol, 2, 4}, new double[] {5, 6, 7})));
        assertFalse(g.sameAs(Grid.of(new int[] {10, 10, 10}, new double[] {2 + 2 * tol, 2, 4}, new double[] {5, 6, 7})));
        assertFalse(g.sameAs(Grid.of(new int[] {10, 10, 10}, new double[] {2, 2, 4 - 2 * tol}, new double[] {5, 6, 7})));
        // the origin may be off by the tolerance times the dimension
        assertTrue(g.sameAs(Grid.of(new int[] {10, 10, 10}, new double[] {2, 2, 4}, new double[] {5 + 9 * tol, 6, 7})));
        assertFalse(g.sameAs(Grid.of(new int[] {10, 10, 10}, new double[] {2, 2, 4}, new double[] {5, 6, 7 + 11 * tol})));
        assertFalse(g.sameAs(Grid.of(new int[] {10, 10, 9}, new double[] {2, 2, 4}, new double[] {5, 6, 7})));
        assertFalse(g.sameAs(new Grid(new int[] {10, 10, 10}, new double[] {2, 2, 4}, new double[] {5, 6, 7},
                new double[] {0, 1, 0, -1, 0, 0, 0, 0, 1})));
        assertTrue(g.sameAs(new Grid(new int[] {10, 10, 10}, new double[] {2, 2, 4}, new double[] {5, 6, 7},
                new double[] {1, 1e-7, 0, -1e-7, 1, 0, 0, 0, 1})));
    }

    /**
     * Each tolerance met exactly, with numbers whose products and differences are exact in doubles: a tolerance
     * is a strict bound (a value at it is out for the orthonormality, singularity and shear tests, in for the
     * same-grid test).
     */
    @Test
    void aValueExactlyAtATolerancesBoundTakesTheStrictSide() {
        double[] origin = {0, 0, 0};
        int[] dims = {4, 4, 4};
        // the first two direction columns' dot product is exactly 1e-4 (1e-4 times 1, plus zeros): not orthonormal
        assertThrows(IllegalArgumentException.class, () -> new Grid(dims, new double[] {1, 1, 1}, origin,
                columns(new double[] {1, 0, 0}, new double[] {1e-4, 1, 0}, new double[] {0, 0, 1})));
        // a second column (1, 1e-9, 0): its length rounds to 1, and what is left of it after taking out the
        // first axis is exactly 1e-9 of that length, the singular bound
        IllegalArgumentException singular = assertThrows(IllegalArgumentException.class, () -> Grid.fromAffine(dims,
                columns(new double[] {1, 0, 0}, new double[] {1, 1e-9, 0}, new double[] {0, 0, 1}), origin));
        assertTrue(singular.getMessage().contains("singular"), singular.getMessage());
        // 1e-4 squared plus 0.999999995 squared is 1 + 2.5e-17, which rounds to 1: two unit columns whose dot
        // product is exactly 1e-4 of their lengths' product, not shear
        assertEquals(1.0, 1e-4 * 1e-4 + 0.999999995 * 0.999999995, 0.0, "the second column's squared length rounds to 1");
        assertFalse(Grid.isSheared(columns(new double[] {1, 0, 0}, new double[] {1e-4, 0.999999995, 0}, new double[] {0, 0, 1})));
        // same grid: the tolerance is 1e-6 of the largest spacing (1 here); 2e-6 - 1e-6 is exactly 1e-6
        Grid g = Grid.of(dims, new double[] {1e-6, 1, 1}, origin);
        assertTrue(g.sameAs(Grid.of(dims, new double[] {2e-6, 1, 1}, origin)), "a spacing off by exactly the tolerance");
        assertTrue(g.sameAs(Grid.of(dims, new double[] {1e-6, 1, 1}, new double[] {0, 0, 4e-6})),
                "an origin off by exactly the tolerance times the dimension");
        assertFalse(g.sameAs(Grid.of(dims, new double[] {1e-6, 1, 1}, new double[] {0, 0, 5e-6})));
        assertTrue(g.sameAs(new Grid(dims, new double[] {1e-6, 1, 1}, origin,
                columns(new double[] {1, 0, 0}, new double[] {1e-6, 1, 0}, new double[] {0, 0, 1}))),
                "a direction entry off by exactly 1e-6");
    }

    @Test
    void localFromWorldUndoesTheDirectionAboutTheOrigin() {
        // direction: voxel axis x along world +y, voxel y along world -x
        Grid g = new Grid(new int[] {4, 5, 6}, new double[] {1, 2, 3}, new double[] {10, 20, 30},
                new double[] {0, -1, 0, 1, 0, 0, 0, 0, 1});
        double[] world = g.worldFromVoxel(3, 4, 5);
        assertArrayEquals(new double[] {10 - 8, 20 + 3, 30 + 15}, world, 1e-12);
        assertArrayEquals(new double[] {10 + 3, 20 + 8, 30 + 15}, g.localFromWorld(world), 1e-12,
                "in the grid's own frame the point lies at origin + (i sx, j sy, k sz)");
        double[][] corners = g.worldCorners();
        assertArrayEquals(new double[] {10, 20, 30}, corners[0], 1e-12);
        assertArrayEquals(g.worldFromVoxel(3, 0, 0), corners[1], 1e-12);
        assertArrayEquals(g.worldFromVoxel(0, 4, 0), corners[2], 1e-12);
        assertArrayEquals(g.worldFromVoxel(0, 0, 5), corners[4], 1e-12);
        assertArrayEquals(world, corners[7], 1e-12);
    }

    @Test
    void histogramsOfStepsAddUpBinByBin() {
        float[] a = {0, 1, 2, 3};
        float[] b = {3, 3, 0.5f};
        Histogram ha = Histogram.of(a, 0, 4, 4);
        Histogram hb = Histogram.of(b, 0, 4, 4);
        Histogram sum = ha.plus(hb);
        assertArrayEquals(new long[] {2, 1, 1, 3}, new long[] {sum.count(0), sum.count(1), sum.count(2), sum.count(3)});
        assertEquals(7, sum.total());
        assertEquals(3, sum.maxCount());
        Volume va = new Volume("a", DataType.FLOAT, new int[] {4, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, a);
        Volume vb = new Volume("b", DataType.FLOAT, new int[] {3, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, b);
        Histogram c = Histogram.combined(List.of(va, vb), 0, 4, 4);
        for (int bin = 0; bin < 4; bin++) {
            assertEquals(sum.count(bin), c.count(bin), "bin " + bin);
        }
        assertThrows(IllegalArgumentException.class, () -> ha.plus(Histogram.of(a, 0, 4, 5)));
        assertThrows(IllegalArgumentException.class, () -> ha.plus(Histogram.of(a, -1, 4, 4)));
        assertThrows(IllegalArgumentException.class, () -> ha.plus(Histogram.of(a, 0, 5, 4)));
        assertThrows(IllegalArgumentException.class, () -> Histogram.of(a, 0, 4, 0));
        Histogram one = Histogram.of(a, 0, 4, 1);
        assertEquals(4, one.count(0));
        assertEquals(2.5, Histogram.of(a, -10, 10, 4).binCentre(2), 1e-12, "bin 2 of [-10, 10] in fours: [0, 5)");
        // an empty range puts everything in the first bin
        assertEquals(3, Histogram.of(new float[] {7, 7, 7}, 7, 7, 3).count(0));
    }

    @Test
    void integralDataGetOneBinPerValueUpTo4096() {
        assertEquals(4096, Histogram.defaultBins(DataType.SHORT, 0, 4095));
        assertEquals(256, Histogram.defaultBins(DataType.SHORT, 0, 4096));
        assertEquals(1, Histogram.defaultBins(DataType.BYTE, 5, 5));
        assertEquals(11, Histogram.defaultBins(DataType.INT, -5.5, 5.5), "integers -5 to 5");
        assertEquals(256, Histogram.defaultBins(DataType.FLOAT, 0, 10));
    }

    @Test
    void theJointHistogramOfAParabolaHasItsGradientsInTheRightBins() {
        // f = 100 + x^2 at x = 0..4: values 100, 101, 104, 109, 116; differences (one-sided at the ends)
        // 1, 2, 4, 6, 7
        float[] f = {100, 101, 104, 109, 116};
        Volume v = new Volume("p", DataType.FLOAT, new int[] {5, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
        GradientVolume g = GradientVolume.of(v);
        double[] magnitudes = {1, 2, 4, 6, 7};
        for (int i = 0; i < 5; i++) {
            assertEquals(magnitudes[i], g.magnitudeAt(i), 7e-4, "magnitude at " + i);
            assertEquals(magnitudes[i], g.voxelMagnitude(i, 0, 0), 7e-4, "magnitude at " + i);
        }
        JointHistogram jh = JointHistogram.of(g, 4, 2);
        assertEquals(4, jh.valueBins());
        assertEquals(2, jh.gradientBins());
        assertEquals(100, jh.minValue());
        assertEquals(116, jh.maxValue());
        assertEquals(7, jh.maxGradient(), 7e-4);
        // value bins of 4 from 100; gradient bins of 3.5 from 0
        long[][] expected = {{2, 0}, {0, 1}, {0, 1}, {0, 1}};
        for (int a = 0; a < 4; a++) {
            for (int b = 0; b < 2; b++) {
                assertEquals(expected[a][b], jh.count(a, b), "value bin " + a + ", gradient bin " + b);
            }
        }
        assertEquals(2, jh.maxCount());
    }

    @Test
    void histogramsOfManyChunksCountEveryValueOnce() {
        // 3.5 chunks of values 0..96 in turn: value m occurs n / 97 times, once more if m < n % 97
        int n = 7 * ParallelCount.CHUNK / 2;
        float[] values = new float[n];
        for (int i = 0; i < n; i++) {
            values[i] = i % 97;
        }
        Histogram h = Histogram.of(values, 0, 96, 97);
        long total = 0;
        for (int m = 0; m < 97; m++) {
            assertEquals(n / 97 + (m < n % 97 ? 1 : 0), h.count(m), "value " + m);
            total += h.count(m);
        }
        assertEquals(n, total);
    }

    @Test
    void theJointHistogramOfAManyChunkRampHasOneGradientBin() {
        // f = x over 256 x 128 x 128 (four chunks): every voxel has gradient magnitude 1, the largest,
        // which falls in the last gradient bin; value bin x holds the 128 x 128 voxels of column x
        int nx = 256;
        int ny = 128;
        int nz = 128;
        float[] f = new float[nx * ny * nz];
        for (int i = 0; i < f.length; i++) {
            f[i] = i % nx;
        }
        Volume v = new Volume("ramp", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
        JointHistogram jh = JointHistogram.of(GradientVolume.of(v), 256, 4);
        for (int a = 0; a < 256; a++) {
            for (int b = 0; b < 4; b++) {
                assertEquals(b == 3 ? ny * nz : 0, jh.count(a, b), "value bin " + a + ", gradient bin " + b);
            }
        }
    }

    @Test
    void aConstantFieldFillsTheFirstBinOfTheJointHistogram() {
        float[] c = new float[27];
        java.util.Arrays.fill(c, -3);
        GradientVolume g = GradientVolume.of(new Volume("c", DataType.FLOAT, new int[] {3, 3, 3}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, c));
        JointHistogram jh = JointHistogram.of(g, 8, 4);
        assertEquals(27, jh.count(0, 0));
        assertEquals(0, jh.maxGradient());
    }

    @Test
    void gradientsAreSampledUpToTheFarFacesAndAreZeroBeyond() {
        // f = x + 2y + 3z: the gradient is (1, 2, 3) everywhere, the borders' one-sided differences too
        int nx = 3;
        int ny = 4;
        int nz = 5;
        float[] f = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    f[i + nx * (j + ny * k)] = i + 2 * j + 3 * k;
                }
            }
        }
        GradientVolume g = GradientVolume.of(new Volume("l", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, f));
        float[] d = new float[3];
        for (int i = 0; i < nx * ny * nz; i++) {
            assertEquals(Math.sqrt(14), g.magnitudeAt(i), 1e-3, "|(1, 2, 3)| at " + i);
        }
        float[][] inside = {{0, 0, 0}, {2, 3, 4}, {1.5f, 2.5f, 3.5f}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}};
        for (float[] p : inside) {
            g.sampleTrilinearVoxel(p[0], p[1], p[2], d);
            assertArrayEquals(new float[] {1, 2, 3}, d, 1e-3f, "trilinear at " + java.util.Arrays.toString(p));
            java.util.Arrays.fill(d, 9);
            g.sampleNearestVoxel(p[0], p[1], p[2], d);
            assertArrayEquals(new float[] {1, 2, 3}, d, 1e-3f, "nearest at " + java.util.Arrays.toString(p));
        }
        float e = 1e-3f;
        float[][] outside = {{-e, 1, 1}, {1, -e, 1}, {1, 1, -e}, {2 + e, 1, 1}, {1, 3 + e, 1}, {1, 1, 4 + e},
            {2.6f, 1, 1}, {1, 3.6f, 1}, {1, 1, 4.6f}, {Float.NaN, 1, 1}};
        for (float[] p : outside) {
            java.util.Arrays.fill(d, 9);
            g.sampleTrilinearVoxel(p[0], p[1], p[2], d);
            assertArrayEquals(new float[] {0, 0, 0}, d, "trilinear at " + java.util.Arrays.toString(p));
            java.util.Arrays.fill(d, 9);
            g.sampleNearestVoxel(p[0], p[1], p[2], d);
            assertArrayEquals(new float[] {0, 0, 0}, d, "nearest at " + java.util.Arrays.toString(p));
        }
    }

    @Test
    void aNonFiniteValueBesideOneConstantValueBecomesThatValue() {
        Volume v = new Volume("c", DataType.FLOAT, new int[] {3, 1, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[] {5, Float.NaN, 5});
        assertEquals(5, v.min());
        assertEquals(5, v.max());
        assertEquals(5, v.voxel(1, 0, 0), "NaN replaced by the minimum");
    }

    @Test
    void cellsAreFoundUpToTheFarFacesAndNotBeyond() {
        Volume v = new Volume("v", DataType.FLOAT, new int[] {3, 4, 5}, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[60]);
        Cell c = new Cell();
        assertTrue(v.locate(2, 3, 4, c));
        assertEquals(1 + 3 * (2 + 4 * 3), c.index, "the last cell, at its far corner");
        assertEquals(1, c.fx, 0);
        assertEquals(1, c.fz, 0);
        assertTrue(v.locate(0, 0, 0, c));
        assertEquals(0, c.index);
        float e = 1e-3f;
        assertFalse(v.locate(2 + e, 1, 1, c));
        assertFalse(v.locate(1, 3 + e, 1, c));
        assertFalse(v.locate(1, 1, 4 + e, c));
        assertFalse(v.locate(1, 1, 5.5f, c));
        assertFalse(v.locate(-e, 1, 1, c));
        assertArrayEquals(Grid.identity(), v.direction());
    }

    @Test
    void aDimensionOfTwoHasAGradientAlongIt() {
        // f = x + 2y + 3z on 2 x 2 x 2: one-sided differences give (1, 2, 3) at every voxel
        float[] f = new float[8];
        for (int k = 0; k < 2; k++) {
            for (int j = 0; j < 2; j++) {
                for (int i = 0; i < 2; i++) {
                    f[i + 2 * (j + 2 * k)] = i + 2 * j + 3 * k;
                }
            }
        }
        GradientVolume g = GradientVolume.of(new Volume("2", DataType.FLOAT, new int[] {2, 2, 2}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, f));
        float[] d = new float[3];
        g.voxelGradient(1, 1, 1, d);
        assertArrayEquals(new float[] {1, 2, 3}, d, 1e-3f);
    }

    @Test
    void blockBoundsAreExactOnAConstantBlockAndWithinAFewUlpsElsewhere() {
        // 8 x 4 x 4: block 0 (x < 4, plus the shared face x = 4) varies, block 1 is the constant -3
        float[] f = new float[8 * 4 * 4];
        for (int k = 0; k < 4; k++) {
            for (int j = 0; j < 4; j++) {
                for (int i = 0; i < 8; i++) {
                    f[i + 8 * (j + 4 * k)] = i < 4 ? -100 + i : -3;
                }
            }
        }
        BlockBounds b = new Volume("b", DataType.FLOAT, new int[] {8, 4, 4}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f)
                .blockBounds();
        assertEquals(2, b.blocksX());
        float slack = 16 * Math.ulp(100f);
        assertTrue(b.lower()[0] <= -100 && b.lower()[0] >= -100 - slack, "lower " + b.lower()[0]);
        assertTrue(b.upper()[0] >= -3 && b.upper()[0] <= -3 + slack, "upper " + b.upper()[0]);
        assertEquals(-3f, b.lower()[1], "a constant block needs no slack");
        assertEquals(-3f, b.upper()[1]);
        // the coarser levels bound their blocks by the largest of them, negative values too
        float[] top = b.upper(b.levels() - 1);
        assertEquals(1, top.length);
        assertEquals(b.upper()[0], top[0]);
        assertEquals(4L * (2 + 2 + 1), b.bytes(), "lower and upper bounds of two blocks, and one coarse box");
    }

    @Test
    void localFromWorldIsTheInverseRotationForAnObliqueGrid() {
        // a rotation by 30 degrees about z, then by 40 degrees about x, then by 25 about y: every entry nonzero
        double[] d = TestMatrices.times(TestMatrices.rotationY(25), TestMatrices.times(TestMatrices.rotationX(40), TestMatrices.rotationZ(30)));
        for (double e : d) {
            assertTrue(Math.abs(e) > 0.05, "every entry nonzero: " + java.util.Arrays.toString(d));
        }
        Grid g = new Grid(new int[] {4, 5, 6}, new double[] {0.5, 2, 3}, new double[] {-10, 20, 7}, d);
        double[] local = g.localFromWorld(g.worldFromVoxel(3, 4, 5));
        assertArrayEquals(new double[] {-10 + 1.5, 20 + 8, 7 + 15}, local, 1e-9);
        double[] dir = g.localFromWorldDirection(new double[] {d[0], d[3], d[6]});
        assertArrayEquals(new double[] {1, 0, 0}, dir, 1e-12, "the grid's first axis");
    }

    @Test
    void anAffineWithANearlyParallelColumnIsSingular() {
        // the third column leans off the first by 1e-10 of its length: singular for a ray caster
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Grid.fromAffine(new int[] {4, 4, 4},
                new double[] {1000, 0, 1000, 0, 1000, 0, 0, 0, 1e-7}, new double[] {0, 0, 0}));
        assertTrue(e.getMessage().contains("singular"), e.getMessage());
    }

    @Test
    void theMaximumFallsInTheLastBin() {
        Histogram h = Histogram.of(new float[] {0, 4, 4}, 0, 4, 4);
        assertEquals(1, h.count(0));
        assertEquals(2, h.count(3));
    }

    @Test
    void memoryIsCountedAndSizesAreWrittenInTheirUnit() {
        Runtime rt = Runtime.getRuntime();
        long a = MemoryBudget.available();
        assertTrue(a <= rt.maxMemory(), "no more than the heap's maximum");
        assertTrue(a >= rt.maxMemory() - rt.totalMemory(), "at least what the heap has not claimed yet");
        assertEquals(null, MemoryBudget.refusal(1024));
        String r = MemoryBudget.refusal(Long.MAX_VALUE / 2);
        assertTrue(r.startsWith("needs ") && r.endsWith(" free (raise -Xmx)"), r);
        assertEquals("1023 bytes", MemoryBudget.formatBytes(1023));
        assertEquals(String.format("%.1f MB", 1.0), MemoryBudget.formatBytes(1L << 20));
        assertEquals(String.format("%.1f MB", 1.5), MemoryBudget.formatBytes(3L << 19));
        assertEquals(String.format("%.1f GB", 1.0), MemoryBudget.formatBytes(1L << 30));
        assertEquals(String.format("%.1f GB", 2.5), MemoryBudget.formatBytes(5L << 29));
    }

    /**
     * The refusal against a heap whose free bytes the test sets: exactly the free bytes fit, before and after
     * the collection, which is asked for only when the first look falls short, and whose gain is counted.
     */
    @Test
    void aBudgetFitsExactlyTheFreeBytesAndCollectsOnceBeforeRefusing() {
        long[] free = {1000};
        int[] collections = {0};
        Runnable collect = () -> {
            collections[0]++;
            free[0] += 24;
        };
        assertNull(MemoryBudget.refusal(1000, () -> free[0], collect), "exactly the free bytes");
        assertEquals(0, collections[0], "no collection when the bytes fit at once");
        assertNull(MemoryBudget.refusal(1024, () -> free[0], collect), "exactly the free bytes after the collection");
        assertEquals(1, collections[0]);
        free[0] = 1L << 20;
        String r = MemoryBudget.refusal(5L << 29, () -> free[0], () -> collections[0]++);
        assertEquals(2, collections[0], "collected once before refusing");
        assertEquals("needs " + String.format("%.1f GB", 2.5) + " but the heap has " + String.format("%.1f MB", 1.0)
                + " free (raise -Xmx)", r);
    }

    @Test
    void sampleTypesByWidthIntegralityAndSign() {
        assertEquals(DataType.FLOAT, DataType.of(4, false, true));
        assertEquals(DataType.DOUBLE, DataType.of(8, false, true));
        assertNull(DataType.of(2, false, true));
        assertEquals(DataType.CHAR, DataType.of(1, true, true));
        assertEquals(DataType.BYTE, DataType.of(1, true, false));
        assertEquals(DataType.SHORT, DataType.of(2, true, true));
        assertEquals(DataType.USHORT, DataType.of(2, true, false));
        assertEquals(DataType.INT, DataType.of(4, true, true));
        assertEquals(DataType.UINT, DataType.of(4, true, false));
        assertEquals(DataType.LONG, DataType.of(8, true, true));
        assertEquals(DataType.ULONG, DataType.of(8, true, false));
        assertNull(DataType.of(3, true, true));
        for (DataType t : DataType.values()) {
            assertEquals(t, DataType.of(t.bytesPerSample(), t.isIntegral(), t != DataType.BYTE && t != DataType.USHORT
                    && t != DataType.UINT && t != DataType.ULONG));
            boolean avs = t == DataType.BYTE || t == DataType.SHORT || t == DataType.USHORT || t == DataType.INT || t == DataType.FLOAT;
            assertEquals(avs, t.isAvs(), t.toString());
            assertEquals(avs ? t : null, DataType.fromLabel(t.label()), t.toString());
        }
    }

    @Test
    void aCoarserHistogramOfIntegralDataIsTheFineOneRebinnedWithTheCountsOfAScan() {
        java.util.Random rnd = new java.util.Random(3);
        for (int[] range : new int[][] {{-1024, 3000}, {0, 255}, {5, 6}, {7, 7}, {-3000, 9000}, {0, 10000}}) {
            float[] f = new float[20000];
            for (int i = 0; i < f.length; i++) {
                f[i] = range[0] + rnd.nextInt(range[1] - range[0] + 1);
            }
            f[0] = range[0];
            f[1] = range[1];
            Volume v = new Volume("ct", DataType.SHORT, new int[] {100, 20, 10}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
            for (int bins : new int[] {1, 7, 100, 512, 5000}) {
                Histogram scan = Histogram.of(f, v.min(), v.max(), bins);
                Histogram h = Histogram.of(v, bins);
                for (int b = 0; b < bins; b++) {
                    assertEquals(scan.count(b), h.count(b), java.util.Arrays.toString(range) + ", " + bins + " bins, bin " + b);
                }
                assertEquals(bins, h.bins());
            }
        }
        // float data spanning 0 to 255, as many bins as integers but not one value a bin: a scan, the same counts
        float[] q = new float[20000];
        for (int i = 0; i < q.length; i++) {
            q[i] = 255 * rnd.nextFloat();
        }
        q[0] = 0;
        q[1] = 255;
        Volume qv = new Volume("q", DataType.FLOAT, new int[] {100, 20, 10}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, q);
        assertEquals(256, qv.histogram().bins());
        for (int bins : new int[] {3, 7, 100, 1000}) {
            Histogram scan = Histogram.of(q, 0, 255, bins);
            Histogram h = Histogram.of(qv, bins);
            for (int b = 0; b < bins; b++) {
                assertEquals(scan.count(b), h.count(b), "float, " + bins + " bins, bin " + b);
            }
        }
        // float data: a scan, the same counts
        float[] g = new float[1000];
        for (int i = 0; i < g.length; i++) {
            g[i] = (float) rnd.nextGaussian();
        }
        Volume fv = new Volume("f", DataType.FLOAT, new int[] {10, 10, 10}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, g);
        Histogram scan = Histogram.of(g, fv.min(), fv.max(), 100);
        Histogram h = Histogram.of(fv, 100);
        for (int b = 0; b < 100; b++) {
            assertEquals(scan.count(b), h.count(b));
        }
    }
}
