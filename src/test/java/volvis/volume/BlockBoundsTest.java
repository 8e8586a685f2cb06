package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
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

    /**
     * {@link BlockBounds#cellMasks} asks its filter once for each cell of each block it scans, with that block,
     * the cell's index and bounds that hold every trilinear sample in the cell and are its corners' range
     * widened by no more than the block's widening; it sets the cell's bit exactly when the filter says so,
     * and leaves the blocks it does not scan at 0 without asking.
     */
    @Test
    void cellMasksJudgeEachCellOnceByBoundsHoldingItsSamples() {
        for (int[] n : new int[][] {{11, 7, 6}, {1, 5, 3}, {9, 2, 13}}) {
            Volume v = random(n[0], n[1], n[2], n[1] * 17L + n[0]);
            BlockBounds b = v.blockBounds();
            boolean[] scan = new boolean[b.blockCount()];
            for (int i = 0; i < scan.length; i++) {
                scan[i] = i % 3 != 1;
            }
            java.util.Map<Integer, float[]> asked = new java.util.concurrent.ConcurrentHashMap<>();
            java.util.Map<Integer, Integer> blockOf = new java.util.concurrent.ConcurrentHashMap<>();
            long[] masks = BlockBounds.cellMasks(v, scan, (lo, hi, block, cell) -> {
                assertEquals(null, asked.put(cell, new float[] {lo, hi}), "cell " + cell + " asked twice");
                blockOf.put(cell, block);
                // a decision no simple rule reproduces: the filter's answer must land on the cell's own bit
                return Integer.hashCode(cell * 0x9E3779B1) % 5 < 3;
            }, () -> false);
            assertEquals(b.blockCount(), masks.length);
            Random r = new Random(3);
            int cx = Math.max(1, n[0] - 1);
            int cy = Math.max(1, n[1] - 1);
            int cz = Math.max(1, n[2] - 1);
            int cells = 0;
            for (int k = 0; k < cz; k++) {
                for (int j = 0; j < cy; j++) {
                    for (int i = 0; i < cx; i++) {
                        int block = (i >> 2) + b.blocksX() * ((j >> 2) + b.blocksY() * (k >> 2));
                        int cell = i + n[0] * (j + n[1] * k);
                        long bit = masks[block] >>> BlockBounds.cellBit(i, j, k) & 1L;
                        String at = "cell " + i + "," + j + "," + k + " of " + n[0] + "x" + n[1] + "x" + n[2];
                        if (!scan[block]) {
                            assertFalse(asked.containsKey(cell), at + " of an unscanned block was asked");
                            continue;
                        }
                        cells++;
                        float[] bounds = asked.get(cell);
                        assertTrue(bounds != null, at + " not asked");
                        assertEquals(block, blockOf.get(cell), at + ": its block");
                        assertEquals(Integer.hashCode(cell * 0x9E3779B1) % 5 < 3 ? 1L : 0L, bit, at + ": its bit");
                        float mn = Float.POSITIVE_INFINITY;
                        float mx = Float.NEGATIVE_INFINITY;
                        for (int c = 0; c < 8; c++) {
                            float x = v.voxel(Math.min(n[0] - 1, i + (c & 1)), Math.min(n[1] - 1, j + (c >> 1 & 1)),
                                    Math.min(n[2] - 1, k + (c >> 2)));
                            mn = Math.min(mn, x);
                            mx = Math.max(mx, x);
                        }
                        float slack = 16 * Math.ulp(Math.max(Math.abs(b.lower()[block]), Math.abs(b.upper()[block])));
                        assertTrue(bounds[0] <= mn && bounds[0] >= mn - slack, at + ": lower " + bounds[0] + " for " + mn);
                        assertTrue(bounds[1] >= mx && bounds[1] <= mx + slack, at + ": upper " + bounds[1] + " for " + mx);
                        for (int t = 0; t < 20; t++) {
                            float s = v.sampleTrilinearVoxel(n[0] > 1 ? i + r.nextFloat() : 0, n[1] > 1 ? j + r.nextFloat() : 0,
                                    n[2] > 1 ? k + r.nextFloat() : 0);
                            assertTrue(s >= bounds[0] && s <= bounds[1], at + ": sample " + s + " outside " + bounds[0] + ".." + bounds[1]);
                        }
                    }
                }
            }
            assertEquals(cells, asked.size(), "only the scanned blocks' cells are asked");
            for (int blk = 0; blk < masks.length; blk++) {
                if (!scan[blk]) {
                    assertEquals(0L, masks[blk], "an unscanned block's mask");
                }
            }
        }
    }

    /** A cell whose corners are equal interpolates exactly: its bounds are that value, not widened. */
    @Test
    void aConstantCellsBoundsAreItsValue() {
        float[] values = new float[3 * 3 * 3];
        java.util.Arrays.fill(values, 7.25f);
        // one voxel off the value: the cells that touch it vary, the cell (0, 0, 0) does not
        values[2 + 3 * (2 + 3 * 2)] = 9f;
        Volume v = new Volume("c", DataType.FLOAT, new int[] {3, 3, 3}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
        java.util.Map<Integer, float[]> asked = new java.util.concurrent.ConcurrentHashMap<>();
        BlockBounds.cellMasks(v, new boolean[] {true}, (lo, hi, block, cell) -> {
            asked.put(cell, new float[] {lo, hi});
            return true;
        }, () -> false);
        assertArrayEquals(new float[] {7.25f, 7.25f}, asked.get(0));
        float[] varying = asked.get(1 + 3 * (1 + 3 * 1));
        assertTrue(varying[0] < 7.25f && varying[1] > 9f, "the cell at (1, 1, 1) is widened: " + java.util.Arrays.toString(varying));
    }

    @Test
    void cellMasksRefuseAScanOfAnotherGrid() {
        Volume v = random(11, 7, 6, 1);
        // 3 x 2 x 2 blocks
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> BlockBounds.cellMasks(v, new boolean[13],
                (lo, hi, block, cell) -> true, () -> false));
        assertEquals("expected 12 blocks, got 13", e.getMessage());
    }

    /** A superseded build stops: with {@code stop} true from the start no cell is judged; true later, it throws on the way. */
    @Test
    void cellMasksStopWhenToldTo() {
        Volume v = random(30, 30, 30, 2);
        boolean[] scan = new boolean[v.blockBounds().blockCount()];
        java.util.Arrays.fill(scan, true);
        java.util.concurrent.atomic.AtomicInteger judged = new java.util.concurrent.atomic.AtomicInteger();
        assertThrows(java.util.concurrent.CancellationException.class, () -> BlockBounds.cellMasks(v, scan, (lo, hi, block, cell) -> {
            judged.incrementAndGet();
            return true;
        }, () -> true));
        assertEquals(0, judged.get(), "no cell judged");
        java.util.concurrent.atomic.AtomicInteger asked = new java.util.concurrent.atomic.AtomicInteger();
        assertThrows(java.util.concurrent.CancellationException.class, () -> BlockBounds.cellMasks(v, scan, (lo, hi, block, cell) -> true,
                () -> asked.incrementAndGet() > 20));
        assertTrue(asked.get() > 20, "asked as it goes");
    }
}
