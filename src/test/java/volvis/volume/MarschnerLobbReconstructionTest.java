package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The reconstruction filters against the Marschner-Lobb signal's analytic form (Marschner and Lobb
 * 1994: f_M = 6, α = 0.25, sampled 41³ on [-1, 1]³, the project's {@code datasets/marschner-lobb-41.fld}):
 * the value and the gradient's direction at random points, away from the mirrored borders. Nearest and
 * trilinear take their gradient from {@link GradientVolume}'s central differences, as the renderer
 * does; the cubic filters from their analytic derivative. Prints the README's table with
 * {@code -Dvolvis.print=true}.
 */
class MarschnerLobbReconstructionTest {
    static final int N = 41;
    static final int POINTS = 200_000;

    /** RMS and max of |value error|, RMS and max of the gradient's angular error in degrees. */
    record Errors(double rms, double max, double angleRms, double angleMax) {
    }

    enum Filter { NEAREST, TRILINEAR, CATMULL_ROM, CUBIC_BSPLINE }

    static Errors errors(Filter filter) {
        Volume v = Phantoms.marschnerLobb(N);
        GradientVolume gv = GradientVolume.of(v);
        TricubicVolume cubic = switch (filter) {
            case CUBIC_BSPLINE -> v.tricubic(CubicKernel.B_SPLINE);
            case CATMULL_ROM -> v.tricubic(CubicKernel.CATMULL_ROM);
            default -> null;
        };
        Random rnd = new Random(1994);
        float[] g = new float[3];
        float[] work = new float[TricubicVolume.WORK_LENGTH];
        double[] exact = new double[3];
        double sum = 0;
        double max = 0;
        double angleSum = 0;
        double angleMax = 0;
        int angles = 0;
        double scale = 2.0 / (N - 1);
        for (int s = 0; s < POINTS; s++) {
            // voxel coordinates two voxels inside each face, where no filter reads the mirrored border
            float x = 2 + (N - 5) * rnd.nextFloat();
            float y = 2 + (N - 5) * rnd.nextFloat();
            float z = 2 + (N - 5) * rnd.nextFloat();
            double px = -1 + scale * x;
            double py = -1 + scale * y;
            double pz = -1 + scale * z;
            float f = switch (filter) {
                case NEAREST -> {
                    gv.sampleNearestVoxel(x, y, z, g);
                    yield v.sampleNearestVoxel(x, y, z);
                }
                case TRILINEAR -> {
                    gv.sampleTrilinearVoxel(x, y, z, g);
                    yield v.sampleTrilinearVoxel(x, y, z);
                }
                default -> cubic.sampleWithGradient(x, y, z, g, work);
            };
            double e = Math.abs(f - Phantoms.marschnerLobb(px, py, pz));
            sum += e * e;
            max = Math.max(max, e);
            Phantoms.marschnerLobbGradient(px, py, pz, exact);
            double em = Math.sqrt(exact[0] * exact[0] + exact[1] * exact[1] + exact[2] * exact[2]);
            double gm = Math.sqrt((double) g[0] * g[0] + (double) g[1] * g[1] + (double) g[2] * g[2]);
            if (em > 1e-3 && gm > 0) {
                // the analytic gradient is per unit of [-1, 1]³, the sampled one per voxel: only the direction is compared
                double cos = (exact[0] * g[0] + exact[1] * g[1] + exact[2] * g[2]) / (em * gm);
                double a = Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
                angleSum += a * a;
                angleMax = Math.max(angleMax, a);
                angles++;
            }
        }
        return new Errors(Math.sqrt(sum / POINTS), max, Math.sqrt(angleSum / angles), angleMax);
    }

    @Test
    void cubicFiltersReconstructTheSignalFarBetterThanTrilinear() {
        Errors nearest = errors(Filter.NEAREST);
        Errors trilinear = errors(Filter.TRILINEAR);
        Errors catmullRom = errors(Filter.CATMULL_ROM);
        Errors bspline = errors(Filter.CUBIC_BSPLINE);
        if (Boolean.getBoolean("volvis.print")) {
            System.out.println("| filter | value RMS | value max | gradient angle RMS (°) | gradient angle max (°) |");
            System.out.println("|---|---|---|---|---|");
            Object[][] rows = {{"nearest", nearest}, {"trilinear", trilinear}, {"catmull-rom", catmullRom}, {"cubic-bspline", bspline}};
            for (Object[] r : rows) {
                Errors e = (Errors) r[1];
                System.out.printf(Locale.ROOT, "| %s | %.4f | %.4f | %.1f | %.1f |%n", r[0], e.rms(), e.max(), e.angleRms(), e.angleMax());
            }
        }
        assertTrue(trilinear.rms() < nearest.rms() / 1.3, "trilinear beats nearest: " + trilinear + " vs " + nearest);
        assertTrue(catmullRom.rms() < trilinear.rms() / 1.25, "Catmull-Rom beats trilinear: " + catmullRom + " vs " + trilinear);
        assertTrue(bspline.rms() < trilinear.rms() / 2, "the prefiltered B-spline halves trilinear's error: " + bspline + " vs " + trilinear);
        assertTrue(bspline.rms() < catmullRom.rms() / 1.4, "the prefiltered B-spline beats Catmull-Rom: " + bspline + " vs " + catmullRom);
        assertTrue(bspline.angleRms() < trilinear.angleRms() / 1.4, "and its normals: " + bspline + " vs " + trilinear);
        assertTrue(catmullRom.angleRms() < trilinear.angleRms(), "Catmull-Rom's normals beat central differences: " + catmullRom);
    }
}
