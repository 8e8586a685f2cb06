package volvis.app;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import volvis.TestData;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.Scene;

/**
 * A newcomer's first image of every shared volume shows its structure: with the default transfer
 * functions, shaded compositing lights a fair share of the object's silhouette (the pixels where MIP
 * sees more than a tenth of the volume's range above its minimum) with visible brightness.
 */
class FirstLookTest {
    private static final String[] FILES = {
        "fld/headsq-ct.fld", "fld/hydrogen.fld", "fld/mni-t1.fld", "fld/mri-head.fld", "fld/neghip.fld", "fld/stent-ct.fld",
        "vti/vase.vti", "vti/mni-tissues.vti", "nifti/avg152T1_RL.nii.gz", "mhd/HeadMRVolume.mhd", "nrrd/headsq-gzip.nrrd",
        "series/impact-a.pvd",
    };

    @Test
    void everySharedVolumesFirstImageLightsItsSilhouette() throws Exception {
        StringBuilder report = new StringBuilder();
        boolean ok = true;
        try (RaycastRenderer r = new RaycastRenderer()) {
            for (String f : FILES) {
                Path file = TestData.dataset(f);
                RenderSettings composite = RenderSettings.builder().mode(RenderMode.COMPOSITE).shading(true).build();
                Scene scene = RenderOptions.loadScene(file, null, 0, null, null, composite);
                Camera cam = Camera.resetFor(scene.volume(), 0, 0, 1);
                int n = 128;
                int[] mip = r.render(scene, cam, n, n, RenderSettings.builder().mode(RenderMode.MIP).build()).argb();
                int[] img = r.render(scene, cam, n, n, composite).argb();
                int silhouette = 0;
                int lit = 0;
                for (int i = 0; i < mip.length; i++) {
                    if ((mip[i] & 0xFF) > 25) {
                        silhouette++;
                        int b = Math.max(img[i] >> 16 & 0xFF, Math.max(img[i] >> 8 & 0xFF, img[i] & 0xFF));
                        lit += b >= 40 ? 1 : 0;
                    }
                }
                double share = silhouette == 0 ? 0 : lit / (double) silhouette;
                report.append(String.format(Locale.ROOT, "%s %.2f of %d; ", f, share, silhouette));
                ok &= silhouette > 100 && share >= 0.3;
            }
        }
        System.out.println(report);
        assertTrue(ok, "a third of each silhouette lit with brightness 40 of 255 or more: " + report);
    }
}
