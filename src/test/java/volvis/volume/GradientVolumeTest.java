package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
}
