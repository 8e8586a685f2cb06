package volvis.bench;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import volvis.io.AvsWriter;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * Not a test: the scaling tables of docs/PERFORMANCE.md. Renders the Shepp-Logan head phantom at
 * several volume and image sizes, compositing with shading and MIP (step 0.5, trilinear, all cores),
 * and prints the median ms per frame over frames turning about the volume, and the memory per voxel.
 *
 * <pre>
 * mvn -q -B -o package -DskipTests &amp;&amp; mvn -q -B -o test-compile
 * java -Xmx4g -cp target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :) volvis.bench.ScalingBench [N...]
 * java -cp ... volvis.bench.ScalingBench --write 512 FILE.fld   (the phantom as a short .fld file)
 * java -cp ... volvis.bench.ScalingBench --write-stack 512 4 FILE.fld   (4 phantoms stacked along z: 512 x 512 x 2048, 1 GiB of shorts)
 * </pre>
 */
public final class ScalingBench {
    private static final int FRAMES = 6;

    private ScalingBench() {
    }

    /** {@code copies} n^3 phantoms one above the other along z, as one short .fld file, without holding the whole. */
    private static void writeStack(int n, int copies, Path file) throws java.io.IOException {
        Path one = java.nio.file.Files.createTempFile("phantom", ".fld");
        try {
            AvsWriter.write(Phantoms.sheppLoganHead(n), one, "Shepp-Logan head phantom");
            byte[] all = java.nio.file.Files.readAllBytes(one);
            int sep = 0;
            while (!(all[sep] == 0x0C && all[sep + 1] == 0x0C)) {
                sep++;
            }
            String header = new String(all, 0, sep, java.nio.charset.StandardCharsets.US_ASCII)
                    .replace("dim3=" + n + "\n", "dim3=" + (n * copies) + "\n")
                    .replaceAll("max_ext=(\\S+) (\\S+) \\S+", "max_ext=$1 $2 " + (n * copies - 1))
                    .replace("# Shepp-Logan head phantom", "# " + copies + " Shepp-Logan head phantoms stacked, written by volvis.bench.ScalingBench");
            try (java.io.OutputStream out = java.nio.file.Files.newOutputStream(file)) {
                out.write(header.getBytes(java.nio.charset.StandardCharsets.US_ASCII));
                for (int c = 0; c < copies; c++) {
                    out.write(all, sep + (c == 0 ? 0 : 2), all.length - sep - (c == 0 ? 0 : 2));
                }
            }
        } finally {
            java.nio.file.Files.deleteIfExists(one);
        }
    }

    public static void main(String[] args) throws Exception {
        if (args.length == 4 && args[0].equals("--write-stack")) {
            writeStack(Integer.parseInt(args[1]), Integer.parseInt(args[2]), Path.of(args[3]));
            return;
        }
        if (args.length == 3 && args[0].equals("--write")) {
            AvsWriter.write(Phantoms.sheppLoganHead(Integer.parseInt(args[1])), Path.of(args[2]),
                    "Shepp-Logan head phantom, written by volvis.bench.ScalingBench");
            return;
        }
        int[] volumes = args.length > 0 ? Arrays.stream(args).mapToInt(Integer::parseInt).toArray() : new int[] {128, 256, 512};
        int[] images = {256, 512, 1024};
        System.out.println("| volume | bytes/voxel (value + gradient + blocks) | image | composite+shading ms | MIP ms |");
        System.out.println("|---|---|---|---|---|");
        for (int n : volumes) {
            Volume v = Phantoms.sheppLoganHead(n);
            GradientVolume g = GradientVolume.of(v);
            TransferFunction tf = TransferFunction.defaultFor(v);
            Scene scene = new Scene(v, g, tf, new TransferFunction2D(List.of()));
            long blocks = v.blockBounds().bytes();
            double perVoxel = 4 + g.bytesPerVoxel() + (double) blocks / v.voxelCount();
            RenderSettings composite = RenderSettings.builder().step(0.5).shading(true).build();
            RenderSettings mip = RenderSettings.builder().step(0.5).mode(RenderMode.MIP).build();
            try (RaycastRenderer r = new RaycastRenderer()) {
                for (int size : images) {
                    double c = median(r, scene, composite, size);
                    double m = median(r, scene, mip, size);
                    System.out.printf(Locale.ROOT, "| %d^3 | %.3f | %d^2 | %.1f | %.1f |%n", n, perVoxel, size, c, m);
                }
            }
        }
    }

    private static double median(RaycastRenderer r, Scene scene, RenderSettings s, int size) {
        Volume v = scene.volume();
        for (int w = 0; w < 3; w++) {
            r.render(scene, Camera.resetFor(v, 7 * w, 20, 1), size, size, s);
        }
        double[] ms = new double[FRAMES];
        for (int k = 0; k < FRAMES; k++) {
            ms[k] = r.render(scene, Camera.resetFor(v, (k + 1) * 360.0 / FRAMES, 20, 1), size, size, s).millis();
        }
        Arrays.sort(ms);
        return ms[FRAMES / 2];
    }
}
