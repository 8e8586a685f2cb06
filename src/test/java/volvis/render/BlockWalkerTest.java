package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.BlockBounds;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * The block walker's contract, checked sample by sample against a brute-force walk along random rays: runs
 * follow each other and cover every sample, every sample of a run lies in the run's box of blocks, and runs
 * are nearly as long as they can be (a walker that gave up and cut every run to one sample would still
 * render right, only slowly, so only this catches it).
 */
class BlockWalkerTest {
    private static final int NX = 37;
    private static final int NY = 29;
    private static final int NZ = 21;

    /** The block coordinates of sample s's cell as the samplers choose it, or null outside the volume. */
    private static int[] blockOf(Ray r, int s) {
        float x = r.x0 + s * r.dx;
        float y = r.y0 + s * r.dy;
        float z = r.z0 + s * r.dz;
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= NX - 1 && y <= NY - 1 && z <= NZ - 1)) {
            return null;
        }
        int i = Math.min((int) x, NX - 2);
        int j = Math.min((int) y, NY - 2);
        int k = Math.min((int) z, NZ - 2);
        return new int[] {i >> BlockBounds.SHIFT, j >> BlockBounds.SHIFT, k >> BlockBounds.SHIFT};
    }

    /** A ray from a random point inside the volume in a random direction (every fifth along a face's plane), 1 to 200 samples. */
    private static Ray randomRay(Random rnd, int n) {
        Ray r = new Ray();
        r.x0 = rnd.nextFloat() * (NX - 1);
        r.y0 = rnd.nextFloat() * (NY - 1);
        r.z0 = rnd.nextFloat() * (NZ - 1);
        double[] d = {rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()};
        if (n % 5 == 0) {
            d[n % 3] = 0;
        }
        double len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double step = 0.2 + 0.6 * rnd.nextDouble();
        r.dx = (float) (d[0] / len * step);
        r.dy = (float) (d[1] / len * step);
        r.dz = (float) (d[2] / len * step);
        r.samples = 1 + rnd.nextInt(200);
        return r;
    }

    private static boolean inBox(int[] b, int[] box) {
        return b != null && b[0] >= box[0] && b[0] <= box[1] && b[1] >= box[2] && b[1] <= box[3] && b[2] >= box[4] && b[2] <= box[5];
    }

    @Test
    void runsCoverTheRayStayInTheirBoxAndAreNearlyAsLongAsTheyCanBe() {
        Volume v = new Volume("v", DataType.FLOAT, new int[] {NX, NY, NZ}, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[NX * NY * NZ]);
        BlockWalker w = new BlockWalker(v);
        int blocksX = v.blockBounds().blocksX();
        int blocksY = v.blockBounds().blocksY();
        Random rnd = new Random(7);
        long runs = 0;
        long ideal = 0;
        for (int n = 0; n < 400; n++) {
            Ray r = randomRay(rnd, n);
            int mode = n % 4; // cube of radius 0 or 1, aligned level 1 or 2
            w.start(r);
            int expectedFirst = 0;
            while (w.hasNext()) {
                int b = w.locate();
                assertEquals(expectedFirst, w.first, "runs follow each other");
                int[] at = blockOf(r, w.first);
                int[] box;
                if (b < 0) {
                    assertEquals(null, at, "-1 only outside the volume");
                    w.single();
                    box = null;
                } else {
                    assertEquals(at[0] + blocksX * (at[1] + blocksY * at[2]), b, "the located block");
                    if (mode < 2) {
                        w.runInCube(mode, true);
                        box = new int[] {at[0] - mode, at[0] + mode, at[1] - mode, at[1] + mode, at[2] - mode, at[2] + mode};
                    } else {
                        int l = mode - 1;
                        int e = (1 << l) - 1;
                        int x = (at[0] >> l) << l;
                        int y = (at[1] >> l) << l;
                        int z = (at[2] >> l) << l;
                        if (l == 1) {
                            w.runInLevel(1);
                        } else {
                            w.runInLevel(2);
                        }
                        box = new int[] {x, x + e, y, y + e, z, z + e};
                    }
                }
                assertTrue(w.last >= w.first && w.last < r.samples, "a run of at least one sample on the ray");
                for (int s = w.first; s <= w.last && box != null; s++) {
                    assertTrue(inBox(blockOf(r, s), box), "ray " + n + ": sample " + s + " leaves the run's box");
                }
                runs++;
                expectedFirst = w.last + 1;
            }
            assertEquals(r.samples, expectedFirst, "every sample covered");
            // the ideal: a new run only where a sample leaves the box of the run it would belong to
            int s = 0;
            while (s < r.samples) {
                int[] at = blockOf(r, s);
                ideal++;
                if (at == null) {
                    s++;
                    continue;
                }
                int[] box;
                if (mode < 2) {
                    box = new int[] {at[0] - mode, at[0] + mode, at[1] - mode, at[1] + mode, at[2] - mode, at[2] + mode};
                } else {
                    int l = mode - 1;
                    int e = (1 << l) - 1;
                    int x = (at[0] >> l) << l;
                    int y = (at[1] >> l) << l;
                    int z = (at[2] >> l) << l;
                    box = new int[] {x, x + e, y, y + e, z, z + e};
                }
                s++;
                while (s < r.samples && inBox(blockOf(r, s), box)) {
                    s++;
                }
            }
        }
        assertTrue(runs <= ideal + ideal / 20, "runs " + runs + " against at least " + ideal + " needed");
    }

    @Test
    void occupiedRunsPassOverOnlyEmptyBlocksAndStartWhereTheWalkCannotPass() {
        // boxes of 1 in a volume of 0: the isovalue 0.5 leaves the blocks inside a box or outside all empty
        Random rnd = new Random(5);
        Volume v = boxes(rnd);
        EmptyBlocks blocks = EmptyBlocks.ofIsovalues(v.blockBounds(), new float[] {0.5f});
        BlockWalker w = BlockWalker.overEmptyBlocks(v, blocks);
        int blocksX = v.blockBounds().blocksX();
        int blocksY = v.blockBounds().blocksY();
        java.util.function.Predicate<int[]> empty = b -> b != null && blocks.clearance[b[0] + blocksX * (b[1] + blocksY * b[2])] > 0;
        long skipped = 0;
        for (int n = 0; n < 400; n++) {
            Ray r = randomRay(rnd, n);
            // as the renderer clips them: rays end where they leave the volume
            int inside = 0;
            while (inside < r.samples && blockOf(r, inside) != null) {
                inside++;
            }
            r.samples = Math.max(1, inside);
            w.start(r);
            int covered = 0;
            int end;
            while ((end = w.nextOccupied()) >= 0) {
                assertTrue(w.first >= covered && end >= w.first && end < r.samples, "ray " + n + ": runs in order on the ray");
                for (int s = covered; s < w.first; s++) {
                    assertTrue(empty.test(blockOf(r, s)), "ray " + n + ": sample " + s + " passed over outside an empty block");
                    skipped++;
                }
                assertTrue(!empty.test(blockOf(r, w.first)), "ray " + n + ": a run starts where the walk cannot pass");
                covered = end + 1;
            }
            for (int s = covered; s < r.samples; s++) {
                assertTrue(empty.test(blockOf(r, s)), "ray " + n + ": sample " + s + " at the end passed over outside an empty block");
                skipped++;
            }
        }
        assertTrue(skipped > 1000, "the walk passes over empty blocks: " + skipped + " samples");
    }

    /** A volume of 0 with six boxes of 1, 3 to 14 voxels a side, placed and sized by {@code rnd}. */
    private static Volume boxes(Random rnd) {
        float[] f = new float[NX * NY * NZ];
        for (int n = 0; n < 6; n++) {
            int x0 = rnd.nextInt(NX - 8);
            int y0 = rnd.nextInt(NY - 8);
            int z0 = rnd.nextInt(NZ - 8);
            int sx = 3 + rnd.nextInt(12);
            int sy = 3 + rnd.nextInt(12);
            int sz = 3 + rnd.nextInt(10);
            for (int k = z0; k < Math.min(NZ, z0 + sz); k++) {
                for (int j = y0; j < Math.min(NY, y0 + sy); j++) {
                    for (int i = x0; i < Math.min(NX, x0 + sx); i++) {
                        f[i + NX * (j + NY * k)] = 1;
                    }
                }
            }
        }
        return new Volume("v", DataType.FLOAT, new int[] {NX, NY, NZ}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
    }

    /** Walks {@code r} with {@link BlockWalker#nextAbove} at {@code running}; checks each run and returns how many were sampled. */
    private static int walkAbove(BlockWalker w, Ray r, float running, float[] bound, int blocksX, int blocksY, int n) {
        w.start(r);
        int covered = 0;
        int sampled = 0;
        int end;
        while ((end = w.nextAbove(running)) >= 0) {
            assertTrue(w.first >= covered && end >= w.first && end < r.samples, "ray " + n + ": runs in order on the ray");
            for (int s = covered; s < w.first; s++) {
                int[] b = blockOf(r, s);
                assertTrue(b != null && bound[b[0] + blocksX * (b[1] + blocksY * b[2])] <= running,
                        "ray " + n + ": sample " + s + " passed over in a block above the running value");
            }
            int[] b = blockOf(r, w.first);
            assertTrue(b == null || bound[b[0] + blocksX * (b[1] + blocksY * b[2])] > running,
                    "ray " + n + ": a sampled run starts in a block above the running value");
            sampled++;
            covered = end + 1;
        }
        for (int s = covered; s < r.samples; s++) {
            int[] b = blockOf(r, s);
            assertTrue(b != null && bound[b[0] + blocksX * (b[1] + blocksY * b[2])] <= running,
                    "ray " + n + ": sample " + s + " at the end passed over in a block above the running value");
        }
        return sampled;
    }

    /** Rays clipped to the volume, as the renderer clips them. */
    private static Ray clippedRay(Random rnd, int n) {
        Ray r = randomRay(rnd, n);
        int inside = 0;
        while (inside < r.samples && blockOf(r, inside) != null) {
            inside++;
        }
        r.samples = Math.max(1, inside);
        return r;
    }

    @Test
    void runsAboveARunningValuePassOverOnlyBlocksAtOrBelowIt() {
        Random rnd = new Random(11);
        Volume v = boxes(rnd);
        BlockBounds bb = v.blockBounds();
        BlockWalker w = BlockWalker.overBounds(v, bb.upperPyramid());
        long sampled = 0;
        for (int n = 0; n < 400; n++) {
            sampled += walkAbove(w, clippedRay(rnd, n), 0.5f, bb.upper(), bb.blocksX(), bb.blocksY(), n);
        }
        assertTrue(sampled > 100, "rays meet the boxes: " + sampled + " sampled runs");
    }

    @Test
    void aSampledRunGoesOnThroughTheBlocksAboveTheRunningValueThatFollowIt() {
        // every block above the running value: a run for many blocks crossed (up to CHAIN), not one per block
        float[] f = new float[NX * NY * NZ];
        java.util.Arrays.fill(f, 1f);
        Volume v = new Volume("v", DataType.FLOAT, new int[] {NX, NY, NZ}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, f);
        BlockBounds bb = v.blockBounds();
        BlockWalker w = BlockWalker.overBounds(v, bb.upperPyramid());
        Random rnd = new Random(13);
        long runs = 0;
        long crossed = 0;
        for (int n = 0; n < 400; n++) {
            Ray r = clippedRay(rnd, n);
            runs += walkAbove(w, r, 0.5f, bb.upper(), bb.blocksX(), bb.blocksY(), n);
            // the blocks the ray's samples enter, one after another
            int blocks = 0;
            int[] at = null;
            for (int s = 0; s < r.samples; s++) {
                int[] b = blockOf(r, s);
                if (b != null && !java.util.Arrays.equals(b, at)) {
                    blocks++;
                    at = b;
                }
            }
            crossed += blocks;
        }
        assertTrue(crossed > 3 * 400, "rays cross several blocks: " + crossed);
        // rays that go on past the grid: a run through the last blocks stops at the grid's faces (its next block
        // would lie outside, past the arrays' ends at the grid's corners); the samples outside are sampled singly
        for (int n = 0; n < 4000; n++) {
            walkAbove(w, randomRay(rnd, n), 0.5f, bb.upper(), bb.blocksX(), bb.blocksY(), n);
        }
        assertTrue(4 * runs <= crossed, "runs " + runs + " for " + crossed + " blocks crossed: fewer than 4 blocks a run");
    }
}
