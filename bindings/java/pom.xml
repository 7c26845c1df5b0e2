<?xml version="1.0" encoding="UTF-8"?>
<!-- mvn install (from bindings/java): runs `make java` at the repository root (SWIG, the JNI
     library, linked with the static library), compiles the same sources into a jar with the JNI
     library inside, runs the JUnit 5 suite and installs org.neatbiped:neatbiped into ~/.m2.
     Needs the Debian packages of `make deps` and, once, Maven Central for the plugins. CI runs
     the same suite without Maven (make java-test). -->
<project xmlns="http://maven.apache.org/POM/4.0.0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>org.neatbiped</groupId>
  <artifactId>neatbiped</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>
  <name>libneatbiped Java bindings</name>
  <description>NEAT neural controllers for 3D bipedal walking (Allen and Faloutsos), through SWIG and JNI</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <nb.root>${project.basedir}/../..</nb.root>
    <nb.build>${nb.root}/build</nb.build>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>5.9.2</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>   <!-- SWIG + the JNI library + the C reference program of the tests -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.1.0</version>
        <executions>
          <execution>
            <id>make-java</id>
            <phase>generate-sources</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>make</executable>
              <workingDirectory>${nb.root}</workingDirectory>
              <arguments>
                <argument>-f</argument><argument>bindings/java/java.mk</argument>
                <argument>java</argument><argument>build/tests/bindings/nbref</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>   <!-- the SWIG-generated classes and the examples the tests call -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>build-helper-maven-plugin</artifactId>
        <version>3.4.0</version>
        <executions>
          <execution>
            <id>generated-sources</id>
            <phase>generate-sources</phase>
            <goals><goal>add-source</goal></goals>
            <configuration><sources><source>${nb.build}/java/gen</source></sources></configuration>
          </execution>
          <execution>
            <id>examples</id>
            <phase>generate-test-sources</phase>
            <goals><goal>add-test-source</goal></goals>
            <configuration><sources><source>${nb.root}/examples/java</source></sources></configuration>
          </execution>
          <execution>   <!-- the JNI library, at org/neatbiped/native/<os>-<arch>/ as in make java's jar -->
            <id>native</id>
            <phase>generate-resources</phase>
            <goals><goal>add-resource</goal></goals>
            <configuration>
              <resources>
                <resource>
                  <directory>${nb.build}/java/classes</directory>
                  <includes><include>org/neatbiped/native/**</include></includes>
                </resource>
              </resources>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.11.0</version>
        <configuration><release>17</release></configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.1.2</version>
        <configuration>
          <environmentVariables>
            <NB_ROOT>${nb.root}</NB_ROOT>
            <NB_BUILD>${nb.build}</NB_BUILD>
            <NB_REF>${nb.build}/tests/bindings/nbref</NB_REF>
          </environmentVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
