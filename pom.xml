<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>volvis</groupId>
  <artifactId>volvis</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>VolVis</name>
  <description>A desktop volume ray-caster for CT, MRI and simulation volumes, without a GPU.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <jogl.version>2.6.0</jogl.version>
    <junit.version>5.14.2</junit.version>
    <!-- Where the shared test volumes live; tests skip without them, except under CI=true. -->
    <!-- the newest Error Prone that runs on JDK 17 -->
    <errorprone.version>2.42.0</errorprone.version>
    <!-- checks turned off, each for a reason given in docs/RELIABILITY.md -->
    <errorprone.flags></errorprone.flags>
    <volvis.datasets>${project.basedir}/../shared/datasets</volvis.datasets>
  </properties>

  <dependencyManagement>
    <dependencies>
      <!-- One JUnit version for the Jupiter and Platform artifacts, whichever dependency brings them. -->
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.jogamp.jogl</groupId>
      <artifactId>jogl-all-main</artifactId>
      <version>${jogl.version}</version>
    </dependency>
    <dependency>
      <groupId>org.jogamp.gluegen</groupId>
      <artifactId>gluegen-rt-main</artifactId>
      <version>${jogl.version}</version>
      <!-- gluegen's build tool pulls in antlr; nothing needs it at run time -->
      <exclusions>
        <exclusion>
          <groupId>antlr</groupId>
          <artifactId>antlr</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <!-- Command-line parsing: subcommands, typed options, usage text and exit codes. -->
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <!-- JSON for transfer-function presets and the JSON output of info. -->
    <dependency>
      <groupId>com.google.code.gson</groupId>
      <artifactId>gson</artifactId>
      <version>2.13.2</version>
    </dependency>

    <!-- Decompressors for the block compressors VTK writes (vtkLZ4DataCompressor, vtkLZMADataCompressor)
         and NRRD's bzip2 encoding; zlib and gzip come with the JDK. Well-kept libraries instead of
         decoders of our own. at.yawk.lz4 is the maintained continuation of org.lz4:lz4-java. -->
    <dependency>
      <groupId>at.yawk.lz4</groupId>
      <artifactId>lz4-java</artifactId>
      <version>1.14.1</version>
    </dependency>
    <dependency>
      <groupId>org.tukaani</groupId>
      <artifactId>xz</artifactId>
      <version>1.12</version>
    </dependency>
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-compress</artifactId>
      <version>1.28.0</version>
    </dependency>

    <!-- A modern Swing look and feel (light and dark themes, HiDPI); the JOGL panel draws under it. -->
    <dependency>
      <groupId>com.formdev</groupId>
      <artifactId>flatlaf</artifactId>
      <version>3.6</version>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- Coverage-guided fuzzing of the file readers and preset parsers (src/test/java/volvis/io/fuzz):
         @FuzzTest methods run their seeds and saved crash inputs in every test run (regression mode)
         and are fuzzed with JAZZER_FUZZ=1 (profile "fuzz", docs/RELIABILITY.md). Test scope only. It
         pulls JUnit 5.9 artifacts; the junit-bom below keeps every JUnit artifact at ${junit.version}. -->
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <version>0.30.0</version>
      <scope>test</scope>
    </dependency>
    <!-- Drives the real window in GUI tests: robot clicks and drags, fixtures that find components by name. -->
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-swing</artifactId>
      <version>3.17.1</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>volvis</finalName>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <systemPropertyVariables>
            <volvis.datasets>${volvis.datasets}</volvis.datasets>
            <volvis.target>${project.build.directory}</volvis.target>
            <!-- Jazzer's path-traversal sanitizer reports any file opened by a name the input gives; our
                 readers do that by design (NRRD data file, MetaImage ElementDataFile, the files of a .pvd). -->
            <jazzer.disabled_hooks>com.code_intelligence.jazzer.sanitizers.FilePathTraversal</jazzer.disabled_hooks>
          </systemPropertyVariables>
          <!-- java.util.prefs.userRoot: the recent-files list the GUI tests write goes under target/, never into the user's preferences -->
          <argLine>-Xmx3g -Djava.util.prefs.userRoot=${project.build.directory}/test-preferences --add-opens java.base/java.util=ALL-UNNAMED --add-opens java.desktop/java.awt=ALL-UNNAMED --add-opens java.desktop/sun.awt=ALL-UNNAMED</argLine>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <id>copy-libs</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
              <includeScope>runtime</includeScope>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifest>
              <mainClass>volvis.app.Main</mainClass>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
          </archive>
        </configuration>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- Fuzzing (docs/RELIABILITY.md, Fuzzing): `mvn -B -Pfuzz test` fuzzes each target of
         src/test/java/volvis/io/fuzz for fuzz.duration (30 s, what CI runs; -Dfuzz.duration=10m for the
         long run, -Dtest=NrrdFuzzTest for one target). Jazzer fuzzes one @FuzzTest per JVM, so each class
         gets its own fork. A smaller heap than the tests' 3 GB makes a declared huge volume meet the
         readers' MemoryBudget refusal sooner instead of being allocated, and keeps two runs side by side
         within a small machine. -->
    <profile>
      <id>fuzz</id>
      <properties>
        <fuzz.duration>30s</fuzz.duration>
        <fuzz.heap>1g</fuzz.heap>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <configuration>
              <includes>
                <include>volvis/io/fuzz/*FuzzTest.java</include>
              </includes>
              <forkCount>1</forkCount>
              <reuseForks>false</reuseForks>
              <environmentVariables>
                <JAZZER_FUZZ>1</JAZZER_FUZZ>
              </environmentVariables>
              <systemPropertyVariables>
                <jazzer.max_duration>${fuzz.duration}</jazzer.max_duration>
              </systemPropertyVariables>
              <argLine>-Xmx${fuzz.heap}</argLine>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
      <!-- Error Prone (docs/RELIABILITY.md, "Error Prone"): mvn -B -Perrorprone clean test-compile
         Its checks run on every compile of the profile; on JDK 17 the compiler internals it needs are
         opened in .mvn/jvm.config. Not in the default build: see RELIABILITY.md for why. -->
    <profile>
      <id>errorprone</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-compiler-plugin</artifactId>
            <configuration>
              <compilerArgs combine.children="append">
                <arg>-XDcompilePolicy=simple</arg>
                <arg>--should-stop=ifError=FLOW</arg>
                <arg>-XDaddTypeAnnotationsToSymbol=true</arg>
                <arg>-Xplugin:ErrorProne ${errorprone.flags}</arg>
              </compilerArgs>
              <annotationProcessorPaths>
                <path>
                  <groupId>com.google.errorprone</groupId>
                  <artifactId>error_prone_core</artifactId>
                  <version>${errorprone.version}</version>
                </path>
              </annotationProcessorPaths>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- Mutation testing (docs/RELIABILITY.md, "Mutation testing"): not part of the default build.
         mvn -B test-compile org.pitest:pitest-maven:mutationCoverage -Pmutation -Dpit.package=volvis.render
         One package a run (volvis.volume, volvis.tf, volvis.render or volvis.io; -Dpit.package=volvis
         mutates all four), against the tests of those four packages only: the GUI tests need a display and
         open windows, the command-line tests and benchmarks would only slow every mutant down. -->
    <profile>
      <id>mutation</id>
      <properties>
        <pit.package>volvis.render</pit.package>
        <pit.threads>1</pit.threads>
        <!-- narrower runs while killing survivors: -Dpit.classes='volvis.io.NrrdReader*,volvis.io.Base64*'
             -Dpit.tests='volvis.io.NrrdReader*' (the report still goes under pit-reports/PACKAGE) -->
        <pit.classes>${pit.package}.*</pit.classes>
        <pit.tests>volvis.*</pit.tests>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.pitest</groupId>
            <artifactId>pitest-maven</artifactId>
            <version>1.30.2</version>
            <dependencies>
              <dependency>
                <groupId>org.pitest</groupId>
                <artifactId>pitest-junit5-plugin</artifactId>
                <version>1.2.3</version>
              </dependency>
            </dependencies>
            <configuration>
              <targetClasses>${pit.classes}</targetClasses>
              <excludedClasses>
                <param>volvis.gui.*</param>
                <param>volvis.app.*</param>
                <param>volvis.bench.*</param>
                <param>volvis.TestData</param>
              </excludedClasses>
              <targetTests>${pit.tests}</targetTests>
              <excludedTestClasses>
                <param>volvis.gui.*</param>
                <param>volvis.app.*</param>
                <param>volvis.bench.*</param>
                <!-- the Jazzer targets replay their seeds under Jazzer's agent, which PIT's minions cannot
                     bound: every mutant they cover times out. The readers' own tests and FuzzFindingsTest
                     (plain JUnit) stay. -->
                <param>volvis.io.fuzz.*FuzzTest</param>
              </excludedTestClasses>
              <threads>${pit.threads}</threads>
              <timestampedReports>false</timestampedReports>
              <reportsDirectory>${project.build.directory}/pit-reports/${pit.package}</reportsDirectory>
              <outputFormats>
                <param>HTML</param>
                <param>XML</param>
              </outputFormats>
              <jvmArgs>
                <value>-Xmx2g</value>
                <value>-Dvolvis.datasets=${volvis.datasets}</value>
                <value>-Dvolvis.target=${project.build.directory}</value>
                <value>-Djava.util.prefs.userRoot=${project.build.directory}/test-preferences</value>
                <value>-Djava.awt.headless=true</value>
              </jvmArgs>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
  
  </profiles>
</project>
