package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** Inputs at the edge of what makes sense: each renders what it holds, or is refused with one clear line. */
class DegenerateInputTest {
    /** A sheet one voxel thick along {@code flatAxis}: values 50 + 10 i + 5 j + 3 k over a 12 x 12 face. */
    private static Volume sheet(int flatAxis) {
        int[] dims = {12, 12, 12};
        dims[flatAxis] = 1;
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        for (int k = 0; k < dims[2]; k++) {
            for (int j = 0; j < dims[1]; j++) {
                for (int i = 0; i < dims[0]; i++) {
                    v[i + dims[0] * (j + dims[1] * k)] = 50 + 10 * i + 5 * j + 3 * k;
                }
            }
        }
        return new Volume("sheet", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    private static int lit(int[] px) {
        int n = 0;
        for (int p : px) {
            n += (p & 0xFFFFFF) != 0 ? 1 : 0;
        }
        return n;
    }

    @Test
    void aVolumeOneVoxelThickShowsInEveryModeWithAndWithoutJitter() {
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0.2, 0.5, 0.9, 0.8)),
                new ControlPoint(300, new TFColor(1, 0.8, 0.3, 0.8))));
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (int axis = 0; axis < 3; axis++) {
                Volume v = sheet(axis);
                volvis.volume.GradientVolume g = volvis.volume.GradientVolume.of(v);
                // one wide widget over the whole ramp, so that the 2D mode lights the sheet wherever it is seen
                Scene scene = new Scene(v, g, tf, new volvis.tf.TransferFunction2D(List.of(
                        new volvis.tf.TriangleWidget(0.5 * (v.min() + v.max()), (v.max() - v.min()) / g.maxMagnitude(), 0.8, 1, 0.8, 0.5))));
                // face on: the view looks along the flat axis
                double az = axis == 0 ? 90 : 0;
                double el = axis == 1 ? 90 : 0;
                for (double[] view : new double[][] {{az, el}, {az + 30, el == 0 ? 20 : 60}}) {
                    Camera cam = Camera.resetFor(v, view[0], view[1], 1);
                    for (RenderMode m : RenderMode.values()) {
                        if (m == RenderMode.SLICER && view[0] != az) {
                            // oblique, the view plane meets the sheet in a line only
                            continue;
                        }
                        for (boolean shading : new boolean[] {false, true}) {
                            RenderSettings s = RenderSettings.builder().mode(m).shading(shading).build();
                            int[] plain = r.render(scene, cam, 40, 40, s).argb();
                            int[] jittered = r.render(scene, cam, 40, 40, s.toBuilder().jitter(1).build()).argb();
                            String what = m.label() + " of a sheet flat along " + "xyz".charAt(axis) + " at " + view[0] + ", " + view[1];
                            assertTrue(lit(plain) > 200, what + ": " + lit(plain) + " lit pixels");
                            assertArrayEquals(plain, jittered, what + ": jitter changes nothing on a sheet");
                        }
                    }
                }
            }
        }
    }

    @Test
    void theSlicerShowsASheetsValuesFaceOn() {
        Volume v = sheet(2);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 300), false);
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            Camera cam = Camera.resetFor(v, 0, 0, 1);
            int size = 48;
            RenderResult img = r.render(scene, cam, size, size, RenderSettings.builder().mode(RenderMode.SLICER)
                    .interpolation(Interpolation.NEAREST).window(new ColourWindow(v.min(), v.max())).build());
            for (int[] voxel : new int[][] {{2, 3}, {9, 9}, {5, 10}}) {
                double[] p = cam.project(new double[] {voxel[0], voxel[1], 0}, size, size);
                int px = img.pixel((int) p[0], (int) p[1]);
                double value = 50 + 10 * voxel[0] + 5 * voxel[1];
                double grey = (value - v.min()) / (v.max() - v.min());
                assertEquals(255 * grey, Pixels.green(px), 1.0, "voxel " + voxel[0] + ", " + voxel[1]);
            }
        }
    }

    @Test
    void aConstantVolumeShowsItsValueAsTheMaximumInMipAndTheSlicer() {
        Volume v = RenderTestSupport.constant(9, 42);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 100), false);
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (RenderMode m : new RenderMode[] {RenderMode.MIP, RenderMode.SLICER}) {
                for (Interpolation in : Interpolation.values()) {
                    RenderResult img = r.render(scene, Camera.resetFor(v, 30, 20, 1), 21, 21,
                            RenderSettings.builder().mode(m).interpolation(in).build());
                    // the grey map over [min − 1, max]: every voxel is the maximum, so white
                    assertEquals(0xFFFFFFFF, img.pixel(10, 10), m.label() + " " + in);
                    assertEquals(0xFF000000, img.pixel(0, 0), m.label() + " " + in + ": the background stays black");
                }
            }
            // the colour option is unaffected: the transfer function's colour at 42
            RenderResult img = r.render(scene, Camera.resetFor(v, 30, 20, 1), 21, 21,
                    RenderSettings.builder().mode(RenderMode.MIP).colourMap(ColourMap.TRANSFER_FUNCTION).build());
            assertEquals((double) Math.round(255 * 0.42), Pixels.green(img.pixel(10, 10)), 1.0);
        }
    }

    /**
     * An axis of 32773 voxels: from 2^15 on, floats are 1/256 apart, so the first sample of a ray entering
     * through the far face (clipped 0.001 voxel inside it) rounds onto the face itself, x = n − 1 = 32772.
     * Its cell is the last one, n − 2, in the last block; the face's own index, a multiple of the block size
     * (4), would lie in a block past the end. The 2D mode's value pre-test reads that block's gradient bound:
     * the pixel is the widget's colour at full opacity (the constant value is the widget's own, at gradient 0),
     * on each axis.
     */
    @Test
    void aSampleRoundedOntoTheFarFaceOfALongAxisIsClassifiedInTheLastBlock() {
        int[] dims = {2, 2, 2};
        for (int axis = 0; axis < 3; axis++) {
            dims[axis] = 32773;
            float[] values = new float[dims[0] * dims[1] * dims[2]];
            java.util.Arrays.fill(values, 100f);
            Volume v = new Volume("long", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
            Scene scene = new Scene(v, volvis.volume.GradientVolume.of(v), RenderTestSupport.flat(1, 1, 1, 1),
                    new volvis.tf.TransferFunction2D(List.of(new volvis.tf.TriangleWidget(100, 1, 1, 1, 0.6, 0.2))));
            // from 8 voxels beyond the far face, straight back along the axis
            double[] eye = {0.5, 0.5, 0.5};
            eye[axis] = dims[axis] - 1 + 8;
            double[] centre = eye.clone();
            centre[axis] = 0;
            Camera cam = Camera.lookAt(eye, centre, axis == 1 ? new double[] {0, 0, 1} : new double[] {0, 1, 0}, 30, 1);
            try (RaycastRenderer r = new RaycastRenderer(1)) {
                int p = r.render(scene, cam, 1, 1, RenderSettings.builder().mode(RenderMode.TF2D).jitter(0).build()).pixel(0, 0);
                assertEquals(0xFFFF9933, p, "along " + "xyz".charAt(axis) + ": " + Integer.toHexString(p));
            }
            dims[axis] = 2;
        }
    }

    @Test
    void aStepTooSmallForTheVolumeIsRefusedInOneLine() {
        Volume v = RenderTestSupport.constant(11, 1);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0.9), false);
        // the diagonal is 10 √3 = 17.3 world units: 1e5 samples need a step of at least 1.7e-4
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (double step : new double[] {1e-12, 1e-7, 1e-300, 1.5e-4}) {
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                        () -> r.render(scene, Camera.resetFor(v, 0, 0, 1), 8, 8, RenderSettings.builder().step(step).build()));
                assertEquals(-1, e.getMessage().indexOf('\n'));
                assertTrue(e.getMessage().startsWith("step ") && e.getMessage().contains("too small for the volume")
                        && e.getMessage().contains("use a step of at least 0.000174"), e.getMessage());
            }
            // the step the message names renders: rounded up, not to the nearest (0.00100 for a least of 0.001004 would not)
            String said = assertThrows(IllegalArgumentException.class, () -> Frame.checkStep(v, 1e-9)).getMessage();
            Frame.checkStep(v, Double.parseDouble(said.substring(said.lastIndexOf(' ') + 1)));
            assertEquals("0.00101", Frame.upTo3Digits(1.004003e-3));
            assertEquals("0.001", Frame.upTo3Digits(1e-3));
            assertEquals("123000", Frame.upTo3Digits(122001));
            // interactive mode multiplies the step: the product is what counts
            assertThrows(IllegalArgumentException.class, () -> r.render(scene, Camera.resetFor(v, 0, 0, 1), 8, 8,
                    RenderSettings.builder().step(1e-7).interactive(true).interactiveStepFactor(2).build()));
            // just above the bound a frame renders, and takes its samples: opaque white
            RenderResult ok = r.render(scene, Camera.resetFor(v, 0, 0, 1), 8, 8, RenderSettings.builder().step(1.8e-4).build());
            assertTrue(Pixels.green(ok.pixel(4, 4)) > 250);
        }
        // a volume of one voxel has no extent: any step gives one sample per ray
        Frame.checkStep(RenderTestSupport.constant(1, 1), 1e-300);
    }

    @Test
    void theDefaultStepOfAVolumeWhoseSpacingsDifferByThousandsIsTheLeastThatRenders() {
        // spacings 0.001, 1 and 10 over 16 voxels: half the smallest (0.0005) would take 300 000 samples along z alone
        float[] ones = new float[16 * 16 * 16];
        java.util.Arrays.fill(ones, 1);
        Volume v = new Volume("slab", volvis.volume.DataType.FLOAT, new int[] {16, 16, 16}, new double[] {0.001, 1, 10},
                new double[] {0, 0, 0}, ones);
        RenderSettings defaults = RenderSettings.builder().build();
        assertThrows(IllegalArgumentException.class, () -> Frame.checkStep(v, 0.0005));
        double step = Frame.step(v, defaults);
        assertEquals(Frame.leastStep(v), step, 0);
        RaycastRenderer.checkStep(v, defaults);
        assertThrows(IllegalArgumentException.class, () -> Frame.checkStep(v, step / 1.002));
        // an ordinary volume keeps half its smallest spacing
        assertEquals(0.5, Frame.step(RenderTestSupport.constant(11, 1), defaults), 0);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 1), false);
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            // seen from +x, the 15 x 150 face is a tenth of the frame wide, opaque white
            RenderResult img = r.render(scene, Camera.resetFor(v, 90, 0, 1), 64, 64, defaults);
            int lit = 0;
            for (int y = 0; y < 64; y++) {
                for (int x = 0; x < 64; x++) {
                    lit += Pixels.green(img.pixel(x, y)) > 250 ? 1 : 0;
                }
            }
            assertTrue(lit > 64, "the slab renders: " + lit);
        }
    }

    /** A volume of 0 but for one face of its z axis, {@code value}, or (ramp) the values k on slice k. */
    private static Volume zVolume(int n, int nz, boolean ramp, int faceSlice) {
        float[] v = new float[n * n * nz];
        for (int k = 0; k < nz; k++) {
            for (int i = 0; i < n * n; i++) {
                v[i + n * n * k] = ramp ? k : k == faceSlice ? 100 : 0;
            }
        }
        return new Volume("z", DataType.FLOAT, new int[] {n, n, nz}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void theFacesOfTheVolumeCountInMipMinipAndTheAverageWhereverTheSamplesFall() {
        // seen from +z, the rays' samples at half a voxel from the near face end up to half a voxel before the far
        // one; its slice showed at half its value in MIP before the exit point counted (the grey 128 of 254)
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (int face : new int[] {0, 31}) {
                Volume v = zVolume(32, 32, false, face);
                Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0.5), false);
                RenderResult img = r.render(scene, Camera.resetFor(v, 0, 0, 1), 32, 32, RenderSettings.builder().mode(RenderMode.MIP).build());
                for (int y = 12; y < 20; y++) {
                    for (int x = 12; x < 20; x++) {
                        assertTrue(Pixels.green(img.pixel(x, y)) >= 253, "face " + face + " at " + x + ", " + y + ": " + Pixels.green(img.pixel(x, y)));
                    }
                }
            }
            // two slices, 0 and 1: the smallest value along every ray is the far face's 0, and the average the ramp's mean
            Volume thin = zVolume(16, 2, true, -1);
            Scene scene = RenderTestSupport.scene(thin, RenderTestSupport.flat(1, 1, 1, 0.5), false);
            Camera cam = Camera.resetFor(thin, 0, 0, 1);
            RenderResult minip = r.render(scene, cam, 32, 32, RenderSettings.builder().mode(RenderMode.MINIP).jitter(0).build());
            RenderResult mean = r.render(scene, cam, 32, 32, RenderSettings.builder().mode(RenderMode.AVERAGE).jitter(0).build());
            RenderResult jittered = r.render(scene, cam, 32, 32, RenderSettings.builder().mode(RenderMode.AVERAGE).jitter(1).build());
            for (int y = 14; y < 18; y++) {
                for (int x = 14; x < 18; x++) {
                    assertEquals(0, Pixels.green(minip.pixel(x, y)), "MinIP at " + x + ", " + y);
                    // the colour map's grey of 0.5 over [0, 1], within a level (the inset of the faces)
                    assertEquals(127.5, Pixels.green(mean.pixel(x, y)), 1.5, "average at " + x + ", " + y);
                    assertEquals(127.5, Pixels.green(jittered.pixel(x, y)), 1.5, "jittered average at " + x + ", " + y);
                }
            }
        }
    }

    @Test
    void anIsosurfaceAgainstTheFarFaceOrInTheJittersGapIsDrawn() {
        // 100 on the far slice (z = 0), 0 elsewhere: from +z the field crosses 60 at z = 0.4, after the last sample
        // (z = 0.499, 50.1) and before the exit; it was missed, and so drew nothing
        Volume v = zVolume(32, 32, false, 0);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0.5), true);
        RenderSettings iso = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(volvis.render.Isosurface.at(60)))
                .jitter(0).build();
        // the same slab on the near slice, seen with jitter: the crossing at z = 30.6 may lie before the first sample
        Volume near = zVolume(32, 32, false, 31);
        Scene nearScene = RenderTestSupport.scene(near, RenderTestSupport.flat(1, 1, 1, 0.5), true);
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (RenderResult img : new RenderResult[] {r.render(scene, Camera.resetFor(v, 0, 0, 1), 32, 32, iso),
                    r.render(nearScene, Camera.resetFor(near, 0, 0, 1), 32, 32, iso.toBuilder().jitter(1).build())}) {
                for (int y = 12; y < 20; y++) {
                    for (int x = 12; x < 20; x++) {
                        assertTrue(Pixels.green(img.pixel(x, y)) > 100, "the surface at " + x + ", " + y + ": " + Pixels.green(img.pixel(x, y)));
                    }
                }
            }
        }
    }
}
