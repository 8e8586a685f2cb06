package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction2D;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The slicer's planes: across each axis at a position, and facing the viewer. */
class SliceTest {
    /** value = 10 i + 100 j + 1000 k on an anisotropic grid: a plane across an axis shows that axis' index. */
    private static Volume indexField() {
        int nx = 11;
        int ny = 9;
        int nz = 7;
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    v[i + nx * (j + ny * k)] = 10 * i + 100 * j + 1000 * k;
                }
            }
        }
        return new Volume("idx", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1.5, 2}, new double[] {3, -2, 1}, v);
    }

    private static int[] render(Volume v, Slice s, double az, double el) {
        Scene scene = new Scene(v, null, RenderTestSupport.flat(1, 1, 1, 1), new TransferFunction2D(List.of()));
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            return r.render(scene, Camera.resetFor(v, az, el, 1), 64, 64,
                    RenderSettings.builder().mode(RenderMode.SLICER).interpolation(Interpolation.NEAREST).slice(s).build()).argb();
        }
    }

    @Test
    void anAxialSliceShowsTheValuesOfItsPlane() {
        Volume v = indexField();
        for (double pos : new double[] {0, 0.5, 1}) {
            int k = (int) Math.round(pos * 6);
            // seen from +z (face on), every lit pixel lies on plane k: its value's thousands are k
            int[] img = render(v, new Slice(Slice.Axis.Z, pos), 0, 0);
            int lit = 0;
            for (int p : img) {
                int grey = p & 0xFF;
                if (grey == 0) {
                    continue;
                }
                lit++;
                double value = grey / 255.0 * (v.max() - v.min()) + v.min();
                assertEquals(k, Math.floor(value / 1000 + 1e-6), 0.0, "axial slice at " + pos + " shows plane " + k + ": value " + value);
            }
            assertTrue(lit > 400, "the slice fills part of the view: " + lit);
        }
    }

    @Test
    void sagittalAndCoronalSlicesSeenEdgeOnAndFaceOn() {
        Volume v = indexField();
        // a sagittal plane seen from +z is a line; from +x it fills the view
        int edge = count(render(v, new Slice(Slice.Axis.X, 0.3), 0, 0));
        int face = count(render(v, new Slice(Slice.Axis.X, 0.3), 90, 0));
        assertTrue(edge < 120 && face > 400, "edge on " + edge + ", face on " + face);
        int coronal = count(render(v, new Slice(Slice.Axis.Y, 0.7), 0, 89));
        assertTrue(coronal > 400, "a coronal plane seen from +y fills the view: " + coronal);
    }

    @Test
    void theViewAlignedSliceMovesThroughTheVolume() {
        Volume v = indexField();
        // from +z, the view-aligned plane at 0 is the near face (k = 6), at 1 the far face (k = 0)
        assertEquals(6, planeIndex(v, render(v, new Slice(Slice.Axis.VIEW, 0.02), 0, 0)));
        assertEquals(0, planeIndex(v, render(v, new Slice(Slice.Axis.VIEW, 0.98), 0, 0)));
        assertEquals(3, planeIndex(v, render(v, Slice.CENTRE, 0, 0)));
    }

    private static int planeIndex(Volume v, int[] img) {
        int p = img[32 * 64 + 32] & 0xFF;
        double value = p / 255.0 * (v.max() - v.min()) + v.min();
        return (int) Math.floor(value / 1000 + 1e-6);
    }

    private static int count(int[] img) {
        int n = 0;
        for (int p : img) {
            n += (p & 0xFFFFFF) != 0 ? 1 : 0;
        }
        return n;
    }
}
