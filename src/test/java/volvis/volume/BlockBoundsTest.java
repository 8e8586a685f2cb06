package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** The trilinear block bounds and their pyramids against their definitions, on grids that are not whole blocks. */
class BlockBoundsTest {
    private static Volume random(int nx, int ny, int nz, long seed) {
        Random r = new Random(seed);
        float[] v = new float[nx * ny * nz];
        for (int i = 0; i < v.length; i++) {
            v[i] = (float) (r.nextGaussian() * 100 - 20);
        }
        return new Volume("random", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void eachBlockIsBoundedByTheVoxelsOfItsCellsAndNoOthers() {
        // 11 x 7 x 6 voxels: 10 x 6 x 5 cells, blocks of 4 cells with short last ones; 1 x 5 x 3 has a flat axis
        for (int[] n : new int[][] {{11, 7, 6}, {1, 5, 3}, {9, 2, 13}}) {
            Volume v = random(n[0], n[1], n[2], n[0] * 31L + n[2]);
            BlockBounds b = v.blockBounds();
            int bx = Math.max(1, (Math.max(1, n[0] - 1) + 3) / 4);
            int by = Math.max(1, (Math.max(1, n[1] - 1) + 3) / 4);
            int bz = Math.max(1, (Math.max(1, n[2] - 1) + 3) / 4);
            assertEquals(bx, b.blocksX());
            assertEquals(by, b.blocksY());
            assertEquals(bz, b.blocksZ());
            assertEquals(bx * by * bz, b.blockCount());
            for (int kb = 0; kb < bz; kb++) {
                for (int jb = 0; jb < by; jb++) {
                    for (int ib = 0; ib < bx; ib++) {
                        // block ib holds cells 4 ib .. 4 ib + 3, whose voxels run to 4 ib + 4 (within the grid)
                        float mn = Float.POSITIVE_INFINITY;
                        float mx = Float.NEGATIVE_INFINITY;
                        for (int k = 4 * kb; k <= Math.min(n[2] - 1, 4 * kb + 4); k++) {
                            for (int j = 4 * jb; j <= Math.min(n[1] - 1, 4 * jb + 4); j++) {
                                for (int i = 4 * ib; i <= Math.min(n[0] - 1, 4 * ib + 4); i++) {
                                    mn = Math.min(mn, v.voxel(i, j, k));
                                    mx = Math.max(mx, v.voxel(i, j, k));
                                }
                            }
                        }
                        int id = ib + bx * (jb + by * kb);
                        float slack = 16 * Math.ulp(Math.max(Math.abs(mn), Math.abs(mx)));
                        String at = "block " + ib + "," + jb + "," + kb + " of " + n[0] + "x" + n[1] + "x" + n[2];
                        assertTrue(b.lower()[id] <= mn && b.lower()[id] >= mn - slack, at + ": lower " + b.lower()[id] + " for " + mn);
                        assertTrue(b.upper()[id] >= mx && b.upper()[id] <= mx + slack, at + ": upper " + b.upper()[id] + " for " + mx);
                    }
                }
            }
        }
    }

    @Test
    void everyPyramidIsTheMaximumOverAlignedBoxesOfItsBase() {
        // 21 x 30 x 9 voxels: 5 x 8 x 2 blocks, levels of 3 x 4 x 1, 2 x 2 x 1 and 1 x 1 x 1 boxes
        Volume v = random(21, 30, 9, 7);
        BlockBounds b = v.blockBounds();
        assertEquals(4, b.levels());
        float[] negLo = new float[b.blockCount()];
        float[] mag = new float[b.blockCount()];
        for (int i = 0; i < negLo.length; i++) {
            negLo[i] = -b.lower()[i];
            mag[i] = Math.max(Math.abs(b.lower()[i]), Math.abs(b.upper()[i]));
        }
        checkPyramid(b, b.upper(), b.upperPyramid(), "upper");
        checkPyramid(b, negLo, b.negatedLowerPyramid(), "negated lower");
        checkPyramid(b, mag, b.magnitudePyramid(), "magnitude");
        // made once and kept
        assertTrue(b.negatedLowerPyramid() == b.negatedLowerPyramid());
        assertTrue(b.magnitudePyramid() == b.magnitudePyramid());
        for (int l = 0; l < b.levels(); l++) {
            assertTrue(b.upper(l) == b.upperPyramid()[l]);
        }
    }

    private static void checkPyramid(BlockBounds b, float[] base, float[][] p, String what) {
        assertEquals(b.levels(), p.length, what);
        int nx = b.blocksX();
        int ny = b.blocksY();
        int nz = b.blocksZ();
        for (int l = 0; l < p.length; l++) {
            int size = 1 << l;
            int mx = (nx + size - 1) / size;
            int my = (ny + size - 1) / size;
            int mz = (nz + size - 1) / size;
            assertEquals(mx, b.levelBlocksX(l), what + " level " + l);
            assertEquals(my, b.levelBlocksY(l), what + " level " + l);
            assertEquals(mx * my * mz, p[l].length, what + " level " + l);
            for (int k = 0; k < mz; k++) {
                for (int j = 0; j < my; j++) {
                    for (int i = 0; i < mx; i++) {
                        float m = Float.NEGATIVE_INFINITY;
                        for (int c = k * size; c < Math.min(nz, (k + 1) * size); c++) {
                            for (int r = j * size; r < Math.min(ny, (j + 1) * size); r++) {
                                for (int q = i * size; q < Math.min(nx, (i + 1) * size); q++) {
                                    m = Math.max(m, base[q + nx * (r + ny * c)]);
                                }
                            }
                        }
                        assertEquals(m, p[l][i + mx * (j + my * k)], 0, what + " level " + l + " box " + i + "," + j + "," + k);
                    }
                }
            }
        }
        assertEquals(1, p[p.length - 1].length, what + ": one box at the top");
    }
}
